# GLUT for offscreen runs. The sources are written once against backend_p.hpp and built
# twice: librastrum-glut.so over rastrum's GL (when librastrum-gl.so is part of the build)
# and, for the conformance tests only, librastrum-glut-osmesa.so over Mesa's OSMesa.

# The font tables are generated at build time from Debian's font packages.
find_package(Freetype REQUIRED)
set(RASTRUM_GLUT_MONO_FONT /usr/share/fonts/truetype/liberation/LiberationMono-Regular.ttf
    CACHE FILEPATH "TrueType font of GLUT_BITMAP_8_BY_13 and GLUT_BITMAP_9_BY_15")
set(RASTRUM_GLUT_SERIF_FONT /usr/share/fonts/truetype/liberation/LiberationSerif-Regular.ttf
    CACHE FILEPATH "TrueType font of the GLUT_BITMAP_TIMES_ROMAN fonts")
set(RASTRUM_GLUT_SANS_FONT /usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf
    CACHE FILEPATH "TrueType font of the GLUT_BITMAP_HELVETICA fonts")
set(RASTRUM_GLUT_STROKE_FONT /usr/share/hershey-fonts/rowmans.jhf
    CACHE FILEPATH "Hershey font of GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN")

add_executable(rastrum_glut_fontgen fontgen/fontgen.cpp)
target_link_libraries(rastrum_glut_fontgen PRIVATE Freetype::Freetype)
rastrum_warnings(rastrum_glut_fontgen)
set(glut_font_tables ${CMAKE_CURRENT_BINARY_DIR}/glut_font_tables.cpp)
add_custom_command(
  OUTPUT ${glut_font_tables}
  COMMAND rastrum_glut_fontgen ${glut_font_tables} ${RASTRUM_GLUT_MONO_FONT}
          ${RASTRUM_GLUT_SERIF_FONT} ${RASTRUM_GLUT_SANS_FONT} ${RASTRUM_GLUT_STROKE_FONT}
  DEPENDS rastrum_glut_fontgen ${RASTRUM_GLUT_MONO_FONT} ${RASTRUM_GLUT_SERIF_FONT}
          ${RASTRUM_GLUT_SANS_FONT} ${RASTRUM_GLUT_STROKE_FONT}
  COMMENT "Generating GLUT's font tables"
  VERBATIM)

set(glut_sources glut.cpp config.cpp shapes.cpp fonts.cpp ${glut_font_tables})

# rastrum_glut_library(TARGET OUTPUT_NAME BACKEND_SOURCE INCLUDE_DIR LIBS...)
function(rastrum_glut_library target output_name backend include_dir)
  add_library(${target} SHARED ${glut_sources} ${backend})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${output_name}
    VERSION 1.0.0
    SOVERSION 1)
  target_include_directories(${target} PUBLIC ${include_dir}
                                       PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PUBLIC ${ARGN}
                                  PRIVATE rastrum_io rastrum_render3d rastrum_core ${CMAKE_DL_LIBS})
  # The version script exports the glut* entry points and font handles, nothing else.
  target_link_options(${target} PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map -Wl,--no-undefined)
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
  rastrum_warnings(${target})
endfunction()

# (a) librastrum-glut.so over librastrum-gl.so and librastrum-glu.so.
if(TARGET rastrum_gl_shared AND TARGET rastrum_glu_shared)
  rastrum_glut_library(rastrum_glut_shared rastrum-glut backend_rastrum.cpp
                       $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/rastrum-gl>
                       rastrum_gl_shared rastrum_glu_shared)
  add_library(rastrum::glut_shared ALIAS rastrum_glut_shared)
  target_include_directories(rastrum_glut_shared
    PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rastrum-gl>)
endif()

# (b) The reference build over Mesa (tests only). Its GLUT headers are copied beside
# nothing else, so that GL/gl.h and GL/glu.h come from the system, as OSMesa expects.
if(RASTRUM_BUILD_TESTS)
  pkg_check_modules(GLUT_OSMESA REQUIRED IMPORTED_TARGET osmesa)
  find_library(RASTRUM_MESA_GLU_LIBRARY GLU REQUIRED)
  set(osmesa_include ${CMAKE_CURRENT_BINARY_DIR}/osmesa-include)
  foreach(header glut.h freeglut.h freeglut_ext.h)
    configure_file(${PROJECT_SOURCE_DIR}/include/rastrum-gl/GL/${header}
                   ${osmesa_include}/GL/${header} COPYONLY)
  endforeach()
  rastrum_glut_library(rastrum_glut_osmesa rastrum-glut-osmesa backend_osmesa.cpp
                       ${osmesa_include} PkgConfig::GLUT_OSMESA ${RASTRUM_MESA_GLU_LIBRARY})
endif()
