rastrum_test(io_animation_tests SOURCES animation_test.cpp
  LIBS rastrum::io PkgConfig::WEBP ${GIF_LIBRARY})
target_include_directories(io_animation_tests PRIVATE ${GIF_INCLUDE_DIR})
