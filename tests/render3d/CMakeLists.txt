rastrum_test(render3d_tests SOURCES transform3d_test.cpp LIBS rastrum::render3d gmpxx gmp)
