rastrum_module(raster SOURCES line.cpp polygon.cpp half_space.cpp
  DEPS rastrum_core)
