rastrum_module(core SOURCES image.cpp predicates.cpp
  PRIVATE_DEPS gmp)
