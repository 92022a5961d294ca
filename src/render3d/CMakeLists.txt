rastrum_module(render3d
  SOURCES
    transform3d.cpp
    matrix_stack.cpp
    pipeline.cpp
    clip.cpp
    raster3d.cpp
    raster3d_spans.cpp
    coverage.cpp
    worker_pool.cpp
    lighting.cpp
    mesh.cpp
    shapes.cpp
    teapot.cpp
    obj.cpp
  DEPS rastrum_core Threads::Threads
  PRIVATE_DEPS tinyobjloader::tinyobjloader)
