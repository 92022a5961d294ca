# GLUT through its reference build over Mesa's OSMesa: the main loop, the event script,
# the clock, state queries, shapes and fonts. The font tests read the same font files with
# FreeType as the oracle.
if(TARGET rastrum_glut_osmesa)
  find_package(Freetype REQUIRED)
  rastrum_test(glut_tests SOURCES glut_test.cpp glut_shapes_test.cpp glut_fonts_test.cpp
               LIBS rastrum_glut_osmesa rastrum::io Freetype::Freetype)
  target_compile_definitions(glut_tests PRIVATE
    RASTRUM_GLUT_MONO_FONT="${RASTRUM_GLUT_MONO_FONT}"
    RASTRUM_GLUT_SERIF_FONT="${RASTRUM_GLUT_SERIF_FONT}"
    RASTRUM_GLUT_SANS_FONT="${RASTRUM_GLUT_SANS_FONT}"
    RASTRUM_GLUT_STROKE_FONT="${RASTRUM_GLUT_STROKE_FONT}")
endif()
# The same tests over rastrum's own GL, when librastrum-gl.so is part of the build.
if(TARGET rastrum_glut_shared)
  find_package(Freetype REQUIRED)
  rastrum_test(glut_rastrum_tests SOURCES glut_test.cpp glut_shapes_test.cpp glut_fonts_test.cpp
               LIBS rastrum_glut_shared rastrum::io Freetype::Freetype)
  target_compile_definitions(glut_rastrum_tests PRIVATE RASTRUM_GLUT_TEST_OVER_RASTRUM
    RASTRUM_GLUT_MONO_FONT="${RASTRUM_GLUT_MONO_FONT}"
    RASTRUM_GLUT_SERIF_FONT="${RASTRUM_GLUT_SERIF_FONT}"
    RASTRUM_GLUT_SANS_FONT="${RASTRUM_GLUT_SANS_FONT}"
    RASTRUM_GLUT_STROKE_FONT="${RASTRUM_GLUT_STROKE_FONT}")
endif()
