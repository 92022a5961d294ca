rastrum_test(halftone_tests SOURCES dither_test.cpp error_diffusion_test.cpp blue_noise_test.cpp
  method_test.cpp error_diffusion_fast_test.cpp palette_test.cpp
  LIBS rastrum::halftone gmpxx gmp)
