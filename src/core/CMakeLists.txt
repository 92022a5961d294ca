rastrum_module(core SOURCES aligned_allocator.cpp image.cpp gray_image.cpp predicates.cpp
  PRIVATE_DEPS gmp)
