# rastrum_bench: the shared workloads (W1 to W8, as the project defines them) through rastrum and
# the anchors, side by side in one binary. Every anchor is optional: one that is missing
# at configure time is left out of the build (and the binary says so when it runs).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(WARNING "Google Benchmark not found (Debian: libbenchmark-dev): bench/ is not built. "
                  "Configure with -DRASTRUM_BUILD_BENCH=OFF to silence this.")
  return()
endif()

add_executable(rastrum_bench main.cpp bench_raster.cpp bench_half_space.cpp bench_fill.cpp
                             bench_clip_line.cpp bench_clip_polygon.cpp bench_color.cpp
                             bench_dither.cpp bench_fractal.cpp bench_skinning.cpp)
target_link_libraries(rastrum_bench PRIVATE rastrum::rastrum benchmark::benchmark)
rastrum_warnings(rastrum_bench)

# Each anchor can be switched off, to build (and test) the binary without it.
option(RASTRUM_BENCH_WITH_OPENCV "Use OpenCV as a benchmark anchor when it is found" ON)
option(RASTRUM_BENCH_WITH_CAIRO "Use cairo as a benchmark anchor when it is found" ON)

# OpenCV (imgproc): Debian ships no CMake package for it, so find the pieces by hand.
if(RASTRUM_BENCH_WITH_OPENCV)
  find_path(RASTRUM_OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4)
  find_library(RASTRUM_OPENCV_IMGPROC_LIBRARY opencv_imgproc)
  find_library(RASTRUM_OPENCV_CORE_LIBRARY opencv_core)
endif()
if(RASTRUM_BENCH_WITH_OPENCV AND RASTRUM_OPENCV_INCLUDE_DIR AND RASTRUM_OPENCV_IMGPROC_LIBRARY
   AND RASTRUM_OPENCV_CORE_LIBRARY)
  target_include_directories(rastrum_bench SYSTEM PRIVATE ${RASTRUM_OPENCV_INCLUDE_DIR})
  target_link_libraries(rastrum_bench PRIVATE ${RASTRUM_OPENCV_IMGPROC_LIBRARY}
                                              ${RASTRUM_OPENCV_CORE_LIBRARY})
  target_compile_definitions(rastrum_bench PRIVATE RASTRUM_HAVE_OPENCV)
  message(STATUS "rastrum_bench: OpenCV anchor: ${RASTRUM_OPENCV_IMGPROC_LIBRARY}")
else()
  message(STATUS "rastrum_bench: OpenCV imgproc not found or switched off, "
                 "built without the OpenCV anchor")
endif()

# cairo
if(RASTRUM_BENCH_WITH_CAIRO)
  pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)
endif()
if(RASTRUM_BENCH_WITH_CAIRO AND CAIRO_FOUND)
  target_link_libraries(rastrum_bench PRIVATE PkgConfig::CAIRO)
  target_compile_definitions(rastrum_bench PRIVATE RASTRUM_HAVE_CAIRO)
  message(STATUS "rastrum_bench: cairo anchor: cairo ${CAIRO_VERSION}")
else()
  message(STATUS "rastrum_bench: cairo not found or switched off, built without the cairo anchor")
endif()

# GEOS (C API) and Clipper 6 (libpolyclipping): the W8 polygon clipping anchors.
option(RASTRUM_BENCH_WITH_GEOS "Use GEOS as a benchmark anchor when it is found" ON)
option(RASTRUM_BENCH_WITH_CLIPPER "Use Clipper (polyclipping) as a benchmark anchor when found" ON)
if(RASTRUM_BENCH_WITH_GEOS)
  pkg_check_modules(BENCH_GEOS QUIET IMPORTED_TARGET geos)
endif()
if(RASTRUM_BENCH_WITH_GEOS AND BENCH_GEOS_FOUND)
  target_link_libraries(rastrum_bench PRIVATE PkgConfig::BENCH_GEOS)
  target_compile_definitions(rastrum_bench PRIVATE RASTRUM_HAVE_GEOS)
  message(STATUS "rastrum_bench: GEOS anchor: GEOS ${BENCH_GEOS_VERSION}")
else()
  message(STATUS "rastrum_bench: GEOS not found or switched off, built without the GEOS anchor")
endif()
if(RASTRUM_BENCH_WITH_CLIPPER)
  pkg_check_modules(BENCH_CLIPPER QUIET IMPORTED_TARGET polyclipping)
endif()
if(RASTRUM_BENCH_WITH_CLIPPER AND BENCH_CLIPPER_FOUND)
  target_link_libraries(rastrum_bench PRIVATE PkgConfig::BENCH_CLIPPER)
  target_compile_definitions(rastrum_bench PRIVATE RASTRUM_HAVE_CLIPPER)
  message(STATUS "rastrum_bench: Clipper anchor: ${BENCH_CLIPPER_LINK_LIBRARIES}")
else()
  message(STATUS "rastrum_bench: Clipper not found or switched off, built without the Clipper "
                 "anchor")
endif()

# W1, W2, W3 in 3D: render3d's pipeline beside Mesa (OSMesa), driven
# through the tests' reference renderer (tests/support), in child processes.
target_sources(rastrum_bench PRIVATE bench_render3d.cpp child_process.cpp)
option(RASTRUM_BENCH_WITH_MESA "Use Mesa (OSMesa) as a benchmark anchor when it is found" ON)
target_compile_definitions(rastrum_bench PRIVATE RASTRUM_RENDER3D_HAS_PIPELINE=1)
if(RASTRUM_BENCH_WITH_MESA)
  pkg_check_modules(BENCH_OSMESA QUIET osmesa)
endif()
if(RASTRUM_BENCH_WITH_MESA AND BENCH_OSMESA_FOUND)
  if(NOT TARGET rastrum_mesa_reference)
    add_subdirectory(${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_BINARY_DIR}/bench/mesa_reference)
  endif()
  target_link_libraries(rastrum_bench PRIVATE rastrum_mesa_reference)
  target_compile_definitions(rastrum_bench PRIVATE RASTRUM_HAVE_MESA)
  message(STATUS "rastrum_bench: Mesa anchor: OSMesa ${BENCH_OSMESA_VERSION}")
else()
  message(STATUS "rastrum_bench: OSMesa not found, switched off or render3d without lighting: "
                 "built without the Mesa anchor")
endif()

# rastrum_halftone_quality: PSNR after a Gaussian blur for every halftoning method, beside
# ImageMagick's dithers. A measurement, not a timed benchmark; OpenCV (when found)
# recomputes its blur as a cross-check.
add_executable(rastrum_halftone_quality halftone_quality.cpp)
target_link_libraries(rastrum_halftone_quality PRIVATE rastrum::halftone rastrum::io)
rastrum_warnings(rastrum_halftone_quality)
if(RASTRUM_BENCH_WITH_OPENCV AND RASTRUM_OPENCV_INCLUDE_DIR AND RASTRUM_OPENCV_IMGPROC_LIBRARY
   AND RASTRUM_OPENCV_CORE_LIBRARY)
  target_include_directories(rastrum_halftone_quality SYSTEM PRIVATE ${RASTRUM_OPENCV_INCLUDE_DIR})
  target_link_libraries(rastrum_halftone_quality PRIVATE ${RASTRUM_OPENCV_IMGPROC_LIBRARY}
                                                         ${RASTRUM_OPENCV_CORE_LIBRARY})
  target_compile_definitions(rastrum_halftone_quality PRIVATE RASTRUM_HAVE_OPENCV)
endif()

# Little CMS 2: the W6 colour conversion anchor.
option(RASTRUM_BENCH_WITH_LCMS2 "Use Little CMS as a benchmark anchor when it is found" ON)
if(RASTRUM_BENCH_WITH_LCMS2)
  pkg_check_modules(BENCH_LCMS2 QUIET IMPORTED_TARGET lcms2)
endif()
if(RASTRUM_BENCH_WITH_LCMS2 AND BENCH_LCMS2_FOUND)
  target_link_libraries(rastrum_bench PRIVATE PkgConfig::BENCH_LCMS2)
  target_compile_definitions(rastrum_bench PRIVATE RASTRUM_HAVE_LCMS2)
  message(STATUS "rastrum_bench: Little CMS anchor: lcms2 ${BENCH_LCMS2_VERSION}")
else()
  message(STATUS "rastrum_bench: Little CMS not found or switched off, built without the "
                 "lcms2 anchor")
endif()

# rastrum_w7_input: the W7 picture as PGM and PNG files, for bench/w7_end_to_end.sh.
add_executable(rastrum_w7_input w7_input.cpp)
target_link_libraries(rastrum_w7_input PRIVATE rastrum::io)
rastrum_warnings(rastrum_w7_input)

# One iteration of every benchmark, each drawing checked: seconds, for CI.
if(BUILD_TESTING OR RASTRUM_BUILD_TESTS)
  add_test(NAME bench_smoke COMMAND rastrum_bench --smoke)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 120 LABELS bench COST 500)
endif()

target_sources(rastrum_bench PRIVATE bench_gl.cpp)
# Frames through the OpenGL 1.x C API: one program built against rastrum's GL library and
# against Mesa's OSMesa, each run as a child process by bench_gl.cpp (gears, W1, W3).
if(TARGET rastrum_gl_shared)
  add_executable(rastrum_gl_frames gl_frames/gl_frames.cpp child_process.cpp)
  target_include_directories(rastrum_gl_frames BEFORE PRIVATE ${PROJECT_SOURCE_DIR}/include/rastrum-gl)
  target_include_directories(rastrum_gl_frames PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(rastrum_gl_frames PRIVATE rastrum_gl_shared rastrum::core)
  rastrum_warnings(rastrum_gl_frames)
  add_dependencies(rastrum_bench rastrum_gl_frames)
  target_compile_definitions(rastrum_bench PRIVATE
    RASTRUM_GL_FRAMES="$<TARGET_FILE:rastrum_gl_frames>")
  if(RASTRUM_BENCH_WITH_MESA AND BENCH_OSMESA_FOUND)
    add_executable(mesa_gl_frames gl_frames/gl_frames.cpp child_process.cpp)
    target_include_directories(mesa_gl_frames PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(mesa_gl_frames PRIVATE RASTRUM_FRAMES_OSMESA)
    target_link_libraries(mesa_gl_frames PRIVATE ${BENCH_OSMESA_LINK_LIBRARIES} rastrum::core)
    rastrum_warnings(mesa_gl_frames)
    add_dependencies(rastrum_bench mesa_gl_frames)
    target_compile_definitions(rastrum_bench PRIVATE
      MESA_GL_FRAMES="$<TARGET_FILE:mesa_gl_frames>")
  endif()
endif()
