rastrum_module(core SOURCES image.cpp gray_image.cpp predicates.cpp
  PRIVATE_DEPS gmp)
