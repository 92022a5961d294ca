rastrum_test(geometry_tests SOURCES polygon2_test.cpp
  LIBS rastrum::geometry gmpxx gmp)
rastrum_test(transform2d_tests SOURCES transform2d_test.cpp LIBS rastrum::geometry gmpxx gmp)
# Clipping tests use GEOS as the oracle (a test-only dependency).
pkg_check_modules(GEOS REQUIRED IMPORTED_TARGET geos)
# WKT and Sutherland-Hodgman against GEOS.
rastrum_test(wkt_sh_tests SOURCES wkt_test.cpp sutherland_hodgman_test.cpp
  LIBS rastrum::geometry gmpxx gmp PkgConfig::GEOS)
# Weiler-Atherton against GEOS as the oracle.
rastrum_test(weiler_atherton_tests SOURCES weiler_atherton_test.cpp
  LIBS rastrum::geometry gmpxx gmp PkgConfig::GEOS)
rastrum_test(clip_line_tests SOURCES clip_line_test.cpp LIBS rastrum::geometry gmpxx gmp)
