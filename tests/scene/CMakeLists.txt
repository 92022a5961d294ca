rastrum_test(scene_tests SOURCES parse_test.cpp render_test.cpp showcase_test.cpp suggest_test.cpp composite_test.cpp
  limited_display_shapes_test.cpp ifs_shape_test.cpp
  LIBS rastrum::scene)
rastrum_test(scene3d_tests SOURCES scene3d_test.cpp animation_test.cpp LIBS rastrum::scene)
target_compile_definitions(scene3d_tests PRIVATE RASTRUM_EXAMPLE_SCENES="${PROJECT_SOURCE_DIR}/examples/scenes")
