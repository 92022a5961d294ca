# Fuzz targets (configured with CXX=clang++ and -DRASTRUM_FUZZ=ON; the top level already
# compiles everything with -fsanitize=fuzzer-no-link,address,undefined).
#   ./build-fuzz/bin/rastrum_fuzz_scene -dict=tests/fuzz/scene.dict -max_total_time=60 \
#       CORPUS_COPY tests/fuzz/corpus
add_executable(rastrum_fuzz_scene fuzz_scene.cpp)
target_link_libraries(rastrum_fuzz_scene PRIVATE rastrum::scene)
target_link_options(rastrum_fuzz_scene PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_scene)

#   ./build-fuzz/bin/rastrum_fuzz_clip -max_total_time=60 CORPUS_COPY tests/fuzz/corpus-clip
add_executable(rastrum_fuzz_clip fuzz_clip.cpp)
target_link_libraries(rastrum_fuzz_clip PRIVATE rastrum::geometry)
target_link_options(rastrum_fuzz_clip PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_clip)

#   ./build-fuzz/bin/rastrum_fuzz_wkt -dict=tests/fuzz/wkt.dict -max_total_time=60 \
#       CORPUS_COPY tests/fuzz/corpus-wkt
add_executable(rastrum_fuzz_wkt fuzz_wkt.cpp)
target_link_libraries(rastrum_fuzz_wkt PRIVATE rastrum::geometry)
target_link_options(rastrum_fuzz_wkt PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_wkt)

#   ./build-fuzz/bin/rastrum_fuzz_png -dict=tests/fuzz/png.dict -max_total_time=60 \
#       CORPUS_COPY tests/fuzz/corpus-png
add_executable(rastrum_fuzz_png fuzz_png.cpp)
target_link_libraries(rastrum_fuzz_png PRIVATE rastrum::io PkgConfig::ZLIB)
target_link_options(rastrum_fuzz_png PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_png)

#   ./build-fuzz/bin/rastrum_fuzz_ifs -max_total_time=60 CORPUS_COPY tests/fuzz/corpus-ifs
add_executable(rastrum_fuzz_ifs fuzz_ifs.cpp)
target_link_libraries(rastrum_fuzz_ifs PRIVATE rastrum::fractal)
target_link_options(rastrum_fuzz_ifs PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_ifs)

#   ./build-fuzz/bin/rastrum_fuzz_obj -max_total_time=60 CORPUS_COPY tests/fuzz/corpus-obj
add_executable(rastrum_fuzz_obj fuzz_obj.cpp)
target_link_libraries(rastrum_fuzz_obj PRIVATE rastrum::render3d)
target_link_options(rastrum_fuzz_obj PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_obj)

#   ./build-fuzz/bin/rastrum_fuzz_gltf -dict=tests/fuzz/gltf.dict -max_total_time=60 \
#       CORPUS_COPY tests/fuzz/corpus-gltf
add_executable(rastrum_fuzz_gltf fuzz_gltf.cpp)
target_link_libraries(rastrum_fuzz_gltf PRIVATE rastrum::gltf)
target_link_options(rastrum_fuzz_gltf PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_gltf)

#   ./build-fuzz/bin/rastrum_fuzz_glut_events -max_total_time=60 \
#       CORPUS_COPY tests/fuzz/corpus-glut-events
add_executable(rastrum_fuzz_glut_events fuzz_glut_events.cpp
                                        ${PROJECT_SOURCE_DIR}/src/glut/config.cpp)
target_include_directories(rastrum_fuzz_glut_events PRIVATE ${PROJECT_SOURCE_DIR}/src
                                                            ${PROJECT_SOURCE_DIR}/include/rastrum-gl)
target_link_libraries(rastrum_fuzz_glut_events PRIVATE rastrum::core)
target_link_options(rastrum_fuzz_glut_events PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_glut_events)

#   ./build-fuzz/bin/rastrum_fuzz_animation -dict=tests/fuzz/animation.dict -max_total_time=60 \
#       CORPUS_COPY tests/fuzz/corpus-animation
add_executable(rastrum_fuzz_animation fuzz_animation.cpp)
target_include_directories(rastrum_fuzz_animation PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rastrum_fuzz_animation PRIVATE rastrum::io)
target_link_options(rastrum_fuzz_animation PRIVATE -fsanitize=fuzzer)
rastrum_warnings(rastrum_fuzz_animation)
