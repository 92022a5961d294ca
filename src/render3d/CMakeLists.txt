rastrum_module(render3d
  SOURCES
    transform3d.cpp
    matrix_stack.cpp
    pipeline.cpp
    clip.cpp
    raster3d.cpp
    worker_pool.cpp
  DEPS rastrum_core Threads::Threads)
