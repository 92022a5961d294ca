rastrum_module(geometry SOURCES polygon2.cpp clip_line.cpp sutherland_hodgman.cpp weiler_atherton.cpp wkt.cpp transform2d.cpp
  DEPS rastrum_core PRIVATE_DEPS gmp)
