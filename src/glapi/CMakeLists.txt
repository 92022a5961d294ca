# librastrum-gl.so: the C entry points of GL/gl.h and the context API of GL/rastrum.h over
# the gl module, which is linked in statically. Only gl* and rastrum* symbols are exported.
add_library(rastrum_gl_shared SHARED context_api.cpp vertex_commands.cpp state_commands.cpp
            eval_commands.cpp texture_commands.cpp select_commands.cpp pixel_commands.cpp)
add_library(rastrum::gl_shared ALIAS rastrum_gl_shared)
set_target_properties(rastrum_gl_shared PROPERTIES
  OUTPUT_NAME rastrum-gl
  VERSION 1.0.0
  SOVERSION 1
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(rastrum_gl_shared
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/rastrum-gl>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rastrum-gl>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rastrum_gl_shared PRIVATE rastrum_gl)
target_link_options(rastrum_gl_shared PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map -Wl,--no-undefined)
set_property(TARGET rastrum_gl_shared APPEND PROPERTY LINK_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
rastrum_warnings(rastrum_gl_shared)
