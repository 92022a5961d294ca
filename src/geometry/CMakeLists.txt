rastrum_module(geometry SOURCES polygon2.cpp
  DEPS rastrum_core)
