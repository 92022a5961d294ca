# One small program per chapter of the course notes, in course order. Each writes a PNG
# into the current directory; ctest runs them from the build tree.
foreach(example 01_lines 02_polygons 03_half_space 04_fills 05_line_clipping 06_transformations 07_sutherland_hodgman 08_weiler_atherton 09_color_models 10_dithering 11_chromaticity 12_palette 13_fractals 14_fractal_dimension 15_chaos_convergence 16_teapot_wireframe 17_pipeline 18_fragment_ops 19_skinning)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE rastrum::rastrum)
  rastrum_warnings(example_${example})
  if(RASTRUM_BUILD_TESTS AND NOT RASTRUM_FUZZ)
    add_test(NAME example_${example} COMMAND example_${example}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endforeach()

# GLU's quadrics and tessellator through rastrum's GL front end (docs/glu.md's pictures).
if(TARGET rastrum_glu_shared AND TARGET rastrum_gl_shared)
  add_executable(example_glu_quadrics glu_quadrics.cpp)
  target_link_libraries(example_glu_quadrics PRIVATE rastrum_glu_shared rastrum::io)
  rastrum_warnings(example_glu_quadrics)
  if(RASTRUM_BUILD_TESTS AND NOT RASTRUM_FUZZ)
    add_test(NAME example_glu_quadrics COMMAND example_glu_quadrics
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  # The winding rules side by side (docs/glu.md's tessellation picture).
  add_executable(example_glu_tessellation glu_tessellation.cpp)
  target_link_libraries(example_glu_tessellation PRIVATE rastrum_glu_shared rastrum::io)
  rastrum_warnings(example_glu_tessellation)
  if(RASTRUM_BUILD_TESTS AND NOT RASTRUM_FUZZ)
    add_test(NAME example_glu_tessellation COMMAND example_glu_tessellation
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endif()
add_subdirectory(glut)
