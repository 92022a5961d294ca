rastrum_test(plot_tests SOURCES chromaticity_diagram_test.cpp LIBS rastrum::plot)
