# The CLI tests run the built program; its path comes in as a compile definition.
function(rastrum_cli_test name source)
  rastrum_test(${name} SOURCES ${source} LIBS ${ARGN})
  target_compile_definitions(${name} PRIVATE RASTRUM_CLI_PATH="$<TARGET_FILE:rastrum_cli>")
  add_dependencies(${name} rastrum_cli)
endfunction()

rastrum_cli_test(cli_tests cli_test.cpp rastrum::io rastrum::scene)
rastrum_cli_test(render_frames_cli_tests render_frames_cli_test.cpp rastrum::io)
rastrum_cli_test(clip_cli_tests clip_cli_test.cpp rastrum::geometry)
rastrum_cli_test(clip_line_cli_tests clip_line_cli_test.cpp)
rastrum_cli_test(color_cli_tests color_cli_test.cpp)
rastrum_cli_test(dither_cli_tests dither_cli_test.cpp rastrum::io rastrum::halftone)
rastrum_cli_test(color_spectrum_cli_tests color_spectrum_cli_test.cpp rastrum::io)
rastrum_cli_test(ifs_cli_tests ifs_cli_test.cpp rastrum::io)
rastrum_cli_test(ifs_dimension_cli_tests ifs_dimension_cli_test.cpp)

# rastrum run-gl, over small C programs built against rastrum's GL libraries.
if(TARGET rastrum_gl_shared)
  enable_language(C)
  # No run path: the program finds librastrum-gl only through run-gl's LD_LIBRARY_PATH.
  add_executable(run_gl_frame_writer ${PROJECT_SOURCE_DIR}/tests/glapi/programs/frame_writer.c)
  target_link_libraries(run_gl_frame_writer PRIVATE rastrum_gl_shared)
  set_target_properties(run_gl_frame_writer PROPERTIES C_STANDARD 99 SKIP_BUILD_RPATH ON)
  rastrum_cli_test(run_gl_cli_tests run_gl_cli_test.cpp)
  target_compile_definitions(run_gl_cli_tests PRIVATE
    RASTRUM_FRAME_WRITER_PATH="$<TARGET_FILE:run_gl_frame_writer>")
  add_dependencies(run_gl_cli_tests run_gl_frame_writer rastrum_gl_shared)
  if(TARGET rastrum_glut_shared AND TARGET rastrum_glu_shared)
    add_executable(run_gl_teapot ${PROJECT_SOURCE_DIR}/tests/glapi/programs/spinning_teapot.c)
    target_link_libraries(run_gl_teapot PRIVATE rastrum_glut_shared rastrum_glu_shared
                                                rastrum_gl_shared)
    set_target_properties(run_gl_teapot PROPERTIES C_STANDARD 99 SKIP_BUILD_RPATH ON)
    rastrum_cli_test(run_gl_glut_cli_tests run_gl_glut_cli_test.cpp rastrum::io)
    target_compile_definitions(run_gl_glut_cli_tests PRIVATE
      RASTRUM_TEAPOT_PATH="$<TARGET_FILE:run_gl_teapot>")
    add_dependencies(run_gl_glut_cli_tests run_gl_teapot)
  endif()
endif()
