# GLU 1.3, part 1 (matrices, projection, strings, quadrics, the tessellator), over the GL 1.1 entry points.
# The sources are compiled once; librastrum-glu.so takes its gl* symbols from rastrum's GL
# library when that is part of the build, else from whatever GL library the program
# loads. The tests link the same objects over Mesa's OSMesa.
add_library(rastrum_glu_objects OBJECT matrix.cpp mipmap.cpp nurbs.cpp quadric.cpp strings.cpp
            tess.cpp tess_geometry.cpp ${PROJECT_SOURCE_DIR}/src/gl/pixels.cpp)
target_include_directories(rastrum_glu_objects
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/rastrum-gl>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(rastrum_glu_objects
  PRIVATE RASTRUM_GLU_VERSION_STRING="1.3 rastrum ${PROJECT_VERSION}")
set_target_properties(rastrum_glu_objects PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                     VISIBILITY_INLINES_HIDDEN ON
                                                     POSITION_INDEPENDENT_CODE ON)
target_compile_features(rastrum_glu_objects PUBLIC cxx_std_20)
rastrum_warnings(rastrum_glu_objects)

add_library(rastrum_glu_shared SHARED $<TARGET_OBJECTS:rastrum_glu_objects>)
target_include_directories(rastrum_glu_shared
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include/rastrum-gl>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/rastrum-gl>)
set_target_properties(rastrum_glu_shared PROPERTIES OUTPUT_NAME rastrum-glu
                                                    VERSION 1.3.0 SOVERSION 1)
foreach(gl_target IN ITEMS rastrum_gl_shared rastrum-gl rastrum_gl)
  if(TARGET ${gl_target})
    get_target_property(gl_target_type ${gl_target} TYPE)
    if(gl_target_type STREQUAL "SHARED_LIBRARY")
      target_link_libraries(rastrum_glu_shared PUBLIC ${gl_target})
      target_link_options(rastrum_glu_shared PRIVATE -Wl,--no-undefined)
      break()
    endif()
  endif()
endforeach()
