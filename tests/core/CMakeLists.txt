rastrum_test(core_tests SOURCES vec_test.cpp image_test.cpp png_test.cpp predicates_test.cpp
  LIBS rastrum::core rastrum::io PkgConfig::SPNG gmpxx gmp)
