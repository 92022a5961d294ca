rastrum_test(geometry_tests SOURCES polygon2_test.cpp
  LIBS rastrum::geometry gmpxx gmp)
rastrum_test(transform2d_tests SOURCES transform2d_test.cpp LIBS rastrum::geometry gmpxx gmp)
