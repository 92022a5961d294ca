# Exact rationals (GMP) are the oracle for the derived matrix.
rastrum_test(color_tests SOURCES models_test.cpp lab8_test.cpp perception_test.cpp
  lab_image_test.cpp
  LIBS rastrum::color gmpxx gmp)
rastrum_test(cie_tests SOURCES cie_test.cpp LIBS rastrum::color gmpxx gmp)
