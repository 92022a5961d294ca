rastrum_test(fractal_tests SOURCES ifs_test.cpp render_test.cpp LIBS rastrum::fractal)
rastrum_test(fractal_dimension_tests SOURCES dimension_test.cpp hausdorff_test.cpp
  LIBS rastrum::fractal)
