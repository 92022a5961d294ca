rastrum_test(raster_tests SOURCES line_test.cpp polygon_test.cpp
  LIBS rastrum::raster gmpxx gmp)
rastrum_test(fill_tests SOURCES fill_test.cpp LIBS rastrum::raster)
rastrum_test(line_clip_tests SOURCES line_clip_test.cpp LIBS rastrum::raster)
rastrum_test(half_space_tests SOURCES half_space_test.cpp LIBS rastrum::raster gmpxx gmp)
