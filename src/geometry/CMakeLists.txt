rastrum_module(geometry SOURCES polygon2.cpp sutherland_hodgman.cpp weiler_atherton.cpp
  DEPS rastrum_core)
