rastrum_module(render3d
  SOURCES
    transform3d.cpp
    texture.cpp
    texture_spans.cpp
    matrix_stack.cpp
    pipeline.cpp
    clip.cpp
    feedback.cpp
    raster3d.cpp
    raster3d_spans.cpp
    fill_words.cpp
    coverage.cpp
    worker_pool.cpp
    lighting.cpp
    mesh.cpp
    shapes.cpp
    teapot.cpp
    obj.cpp
  DEPS rastrum_core Threads::Threads
  PRIVATE_DEPS tinyobjloader::tinyobjloader)
# The span kernels must compute the per-pixel loop's products and sums exactly: no fused
# multiply-adds where the loop rounds twice.
set_source_files_properties(raster3d_spans.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
