# nlohmann_json is header-only and used only inside the loader: BUILD_INTERFACE keeps it
# out of the installed package's link interface.
rastrum_module(scene SOURCES scene.cpp parse.cpp suggest.cpp showcase.cpp showcase_gl.cpp
  parse3d.cpp parse_anim.cpp scene3d_model.cpp scene3d.cpp
  DEPS rastrum_core rastrum_raster rastrum_geometry rastrum_color rastrum_halftone rastrum_plot rastrum_fractal rastrum_render3d rastrum_anim rastrum_gltf rastrum_gl
  PRIVATE_DEPS $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
# The OpenGL panel of the showcase uses GL's enum values from the project's own GL/gl.h.
target_include_directories(rastrum_scene PRIVATE ${PROJECT_SOURCE_DIR}/include/rastrum-gl)
