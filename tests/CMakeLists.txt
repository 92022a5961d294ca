find_package(GTest REQUIRED)
include(GoogleTest)

# rastrum_test(NAME SOURCES... [LIBS ...]) builds one GoogleTest binary and registers its tests.
function(rastrum_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  rastrum_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(raster)
add_subdirectory(geometry)
add_subdirectory(scene)
add_subdirectory(cli)
add_subdirectory(install)
