rastrum_module(raster SOURCES line.cpp polygon.cpp exact_predicate.cpp
  DEPS rastrum_core
  PRIVATE_DEPS gmp)
