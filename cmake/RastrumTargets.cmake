# Helpers shared by every module's CMakeLists.txt.

# Warnings as errors on the project's own code only.
function(rastrum_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()

# rastrum_module(NAME SOURCES... [DEPS ...] [PRIVATE_DEPS ...]) declares the library
# rastrum_NAME (alias rastrum::NAME) with the public headers in include/rastrum/NAME.
function(rastrum_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(rastrum_${name} ${ARG_SOURCES})
  add_library(rastrum::${name} ALIAS rastrum_${name})
  set_target_properties(rastrum_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME rastrum_${name})
  target_include_directories(rastrum_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(rastrum_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  # Consumers of the public headers need C++20 too.
  target_compile_features(rastrum_${name} PUBLIC cxx_std_20)
  rastrum_warnings(rastrum_${name})
  set_property(GLOBAL APPEND PROPERTY RASTRUM_MODULES rastrum_${name})
endfunction()
