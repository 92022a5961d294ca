cmake_minimum_required(VERSION 3.25)
project(rastrum VERSION 0.1.0 DESCRIPTION "Exact, fast raster graphics from first principles"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RASTRUM_BUILD_TESTS "Build the tests" ON)
option(RASTRUM_BUILD_BENCH "Build the benchmarks (needs Google Benchmark; anchors optional)" ON)
option(RASTRUM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RASTRUM_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(GNUInstallDirs)
include(cmake/RastrumTargets.cmake)

if(RASTRUM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RASTRUM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(ZLIB REQUIRED IMPORTED_TARGET zlib)
find_package(Threads REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_path(GMP_INCLUDE_DIR gmp.h REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp libwebpmux libwebpdemux)
find_library(GIF_LIBRARY gif REQUIRED)
find_path(GIF_INCLUDE_DIR gif_lib.h REQUIRED)

# Module libraries, in dependency order (docs/architecture.md draws the same graph).
add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/raster)
add_subdirectory(src/geometry)
add_subdirectory(src/fractal)
add_subdirectory(src/render3d)
add_subdirectory(src/anim)
add_subdirectory(src/gltf)
add_subdirectory(src/gl)
add_subdirectory(src/color)
add_subdirectory(src/halftone)
add_subdirectory(src/plot)
add_subdirectory(src/scene)
# librastrum-gl.so, the C face of the gl module; GLU and GLUT link against it.
if(TARGET rastrum_gl)
  add_subdirectory(src/glapi)
endif()
add_subdirectory(src/glu)
add_subdirectory(src/glut)

add_library(rastrum INTERFACE)
add_library(rastrum::rastrum ALIAS rastrum)
target_link_libraries(rastrum INTERFACE rastrum_core rastrum_io rastrum_raster rastrum_geometry
                                        rastrum_color rastrum_halftone rastrum_plot
                                        rastrum_fractal rastrum_render3d rastrum_anim
                                        rastrum_gltf rastrum_scene)
set_target_properties(rastrum PROPERTIES EXPORT_NAME rastrum)

add_subdirectory(apps/rastrum)

option(RASTRUM_BUILD_EXAMPLES "Build the examples (one per chapter of the course notes)" ON)
if(RASTRUM_BUILD_EXAMPLES AND NOT RASTRUM_FUZZ)
  if(RASTRUM_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(examples)
endif()

if(RASTRUM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(RASTRUM_BUILD_TESTS AND NOT RASTRUM_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RASTRUM_BUILD_BENCH AND NOT RASTRUM_SANITIZE AND NOT RASTRUM_FUZZ)
  add_subdirectory(bench)
endif()

include(cmake/RastrumInstall.cmake)
include(cmake/RastrumGlInstall.cmake)
