rastrum_test(geometry_tests SOURCES polygon2_test.cpp
  LIBS rastrum::geometry gmpxx gmp)
