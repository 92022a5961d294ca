# Exact rationals (GMP) are the oracle for the derived matrix.
rastrum_test(color_tests SOURCES models_test.cpp lab8_test.cpp perception_test.cpp
  LIBS rastrum::color gmpxx gmp)
