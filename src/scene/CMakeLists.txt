rastrum_module(scene SOURCES scene.cpp
  DEPS rastrum_core rastrum_raster
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
