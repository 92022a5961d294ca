rastrum_test(scene_tests SOURCES parse_test.cpp render_test.cpp showcase_test.cpp suggest_test.cpp composite_test.cpp
  limited_display_shapes_test.cpp ifs_shape_test.cpp
  LIBS rastrum::scene)
