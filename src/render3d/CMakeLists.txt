rastrum_module(render3d
  SOURCES
    transform3d.cpp
    matrix_stack.cpp
  DEPS rastrum_core)
