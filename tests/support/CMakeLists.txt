# rastrum_mesa_reference: Mesa's OSMesa driven from render3d's state, the reference renderer
# of the 3D tests and the anchor of the 3D benchmarks. Test and benchmark code only.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(rastrum_mesa_reference STATIC mesa_reference.cpp)
target_include_directories(rastrum_mesa_reference PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rastrum_mesa_reference PUBLIC rastrum::render3d PRIVATE PkgConfig::OSMESA)
rastrum_warnings(rastrum_mesa_reference)
