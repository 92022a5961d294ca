# nlohmann_json is header-only and used only by the JSON reader: BUILD_INTERFACE keeps it
# out of the installed package's link interface.
rastrum_module(fractal SOURCES ifs.cpp parse.cpp chaos.cpp deterministic.cpp colorize.cpp
  dimension.cpp hausdorff.cpp
  DEPS rastrum_core rastrum_geometry rastrum_raster
  PRIVATE_DEPS Threads::Threads $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
