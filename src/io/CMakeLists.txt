rastrum_module(io SOURCES png.cpp animation.cpp DEPS rastrum_core
  PRIVATE_DEPS PkgConfig::SPNG PkgConfig::ZLIB PkgConfig::WEBP ${GIF_LIBRARY})
target_include_directories(rastrum_io PRIVATE ${GIF_INCLUDE_DIR})
