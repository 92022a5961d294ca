rastrum_module(halftone SOURCES dither.cpp blue_noise.cpp error_diffusion.cpp method.cpp palette.cpp
  DEPS rastrum_core rastrum_color)
