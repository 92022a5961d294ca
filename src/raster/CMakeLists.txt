rastrum_module(raster SOURCES line.cpp polygon.cpp half_space.cpp fill.cpp
  DEPS rastrum_core)
