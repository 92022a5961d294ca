rastrum_test(gltf_import_tests SOURCES import_test.cpp skinned_cylinder.cpp
  LIBS rastrum::gltf TinyGLTF::TinyGLTF)
target_compile_definitions(gltf_import_tests
  PRIVATE RASTRUM_GLTF_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
          RASTRUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Writes examples/scenes/skinned_cylinder.gltf (a test checks the committed file is what it
# makes): make_skinned_cylinder examples/scenes/skinned_cylinder.gltf
add_executable(make_skinned_cylinder make_skinned_cylinder.cpp skinned_cylinder.cpp)
target_include_directories(make_skinned_cylinder PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(make_skinned_cylinder PRIVATE TinyGLTF::TinyGLTF)
rastrum_warnings(make_skinned_cylinder)
