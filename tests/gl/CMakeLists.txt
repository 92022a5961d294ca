# The GL 1.x conformance corpus: classic GLUT programs built twice, against rastrum's GL, GLU
# and GLUT libraries and against Mesa (OSMesa, Mesa's libGLU and the same GLUT sources over
# OSMesa), their frames compared pixel by pixel.
enable_language(C)

# The comparison measure, its tests and the command-line tool that the corpus run uses.
add_library(rastrum_gl_image_compare STATIC tools/image_compare.cpp)
target_include_directories(rastrum_gl_image_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tools)
target_link_libraries(rastrum_gl_image_compare PUBLIC rastrum::core)
rastrum_warnings(rastrum_gl_image_compare)

add_executable(gl_image_compare tools/gl_image_compare_main.cpp)
target_link_libraries(gl_image_compare PRIVATE rastrum_gl_image_compare rastrum::io)
rastrum_warnings(gl_image_compare)

rastrum_test(gl_image_compare_tests SOURCES tools/image_compare_test.cpp
             LIBS rastrum_gl_image_compare)

# One entry per program in programs/<name>.c; tolerances.txt names each of them.
set(GL_CORPUS_PROGRAMS
  accum_antialias
  accum_motion_blur
  alpha_test
  bezier_curve
  bezier_mesh
  blend_additive
  blend_transparency
  call_lists_types
  clear_color_depth
  clip_planes
  color_mask
  color_material
  copypixels
  depth_functions
  depth_mask
  display_lists_nested
  drawpixels_zoom
  face_culling
  feedback_buffer
  feedback_types
  fog_modes
  gears
  glu_quadrics
  glut_shapes_solid
  glut_shapes_wire
  glut_text
  interleaved_arrays
  light_directional
  light_local_viewer_specular
  light_positional_attenuation
  light_spot
  light_two_sided
  lights_eight
  line_stipple_wide
  lines_antialiased
  lit_scene_fog
  logic_op_xor
  look_at
  materials_shininess
  matrix_stacks
  normalize_rescale
  nurbs_curve
  nurbs_outlines
  nurbs_surface_maps
  nurbs_trimmed_surface
  pixel_transfer_maps
  points_large_smooth
  polygons_antialiased
  polygon_mode
  polygon_offset
  polygon_stipple
  primitives_lines
  primitives_points
  primitives_quads
  primitives_triangles
  projections
  push_attrib
  readpixels_formats
  rects
  robot_arm
  scene_graph
  scissor
  select_name_stack
  select_picking
  shading_flat_smooth
  stencil_mask
  stencil_ops
  stencil_reflection
  tess_boundary
  tess_star_holes
  texgen_sphere_map
  texture_1d_texgen
  texture_alpha_foliage
  texture_border_texels
  texture_copy_subimage
  texture_env_modes
  texture_glu_mipmaps
  texture_mipmap_plane
  texture_objects_lists
  texture_wrap_modes
  vertex_arrays
  vertex_variants
  viewport_depth_range
)

find_package(PkgConfig REQUIRED)
pkg_check_modules(CORPUS_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CORPUS_GLU REQUIRED IMPORTED_TARGET glu)

# The programs are plain C99 GLUT programs: they must compile cleanly against the system's
# Mesa headers whether or not the libraries below are built yet.
add_library(gl_corpus_sources_check OBJECT)
foreach(program IN LISTS GL_CORPUS_PROGRAMS)
  target_sources(gl_corpus_sources_check PRIVATE programs/${program}.c)
endforeach()
set_target_properties(gl_corpus_sources_check PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                         C_EXTENSIONS OFF)
set(corpus_c_warnings -Wall -Wextra -Wpedantic -Werror)
target_compile_options(gl_corpus_sources_check PRIVATE ${corpus_c_warnings})

set(corpus_rastrum_ready FALSE)
if(TARGET rastrum_glut_shared AND TARGET rastrum_glu_shared AND TARGET rastrum_gl_shared)
  set(corpus_rastrum_ready TRUE)
endif()
set(corpus_mesa_ready FALSE)
if(TARGET rastrum_glut_osmesa)
  set(corpus_mesa_ready TRUE)
endif()

set(corpus_bin ${CMAKE_CURRENT_BINARY_DIR}/programs)
foreach(program IN LISTS GL_CORPUS_PROGRAMS)
  if(corpus_rastrum_ready)
    add_executable(gl_${program}_rastrum programs/${program}.c)
    target_include_directories(gl_${program}_rastrum BEFORE
                               PRIVATE ${PROJECT_SOURCE_DIR}/include/rastrum-gl)
    target_link_libraries(gl_${program}_rastrum
                          PRIVATE rastrum_glut_shared rastrum_glu_shared rastrum_gl_shared m)
    target_compile_options(gl_${program}_rastrum PRIVATE ${corpus_c_warnings})
    set_target_properties(gl_${program}_rastrum PROPERTIES
      C_STANDARD 99 OUTPUT_NAME ${program} RUNTIME_OUTPUT_DIRECTORY ${corpus_bin}/rastrum)
  endif()
  if(corpus_mesa_ready)
    add_executable(gl_${program}_mesa programs/${program}.c)
    target_link_libraries(gl_${program}_mesa
                          PRIVATE rastrum_glut_osmesa PkgConfig::CORPUS_GLU PkgConfig::CORPUS_OSMESA m)
    target_compile_options(gl_${program}_mesa PRIVATE ${corpus_c_warnings})
    set_target_properties(gl_${program}_mesa PROPERTIES
      C_STANDARD 99 OUTPUT_NAME ${program} RUNTIME_OUTPUT_DIRECTORY ${corpus_bin}/mesa)
  endif()
endforeach()

if(corpus_rastrum_ready AND corpus_mesa_ready)
  add_test(NAME gl_conformance
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.sh
                   --programs "${GL_CORPUS_PROGRAMS}"
                   --rastrum ${corpus_bin}/rastrum --mesa ${corpus_bin}/mesa
                   --compare $<TARGET_FILE:gl_image_compare>
                   --tolerances ${CMAKE_CURRENT_SOURCE_DIR}/tolerances.txt
                   --work ${CMAKE_CURRENT_BINARY_DIR}/frames)
  # The longest test: a high cost makes ctest start it first, not leave it for the end.
  set_tests_properties(gl_conformance PROPERTIES TIMEOUT 300 COST 1000)
endif()
