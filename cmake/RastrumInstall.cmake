# Installs headers, libraries, a CMake package (find_package(rastrum) -> rastrum::rastrum)
# and a pkg-config file.
include(CMakePackageConfigHelpers)

get_property(rastrum_modules GLOBAL PROPERTY RASTRUM_MODULES)
install(TARGETS ${rastrum_modules} rastrum EXPORT rastrumTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/rastrum DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rastrum_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT rastrumTargets NAMESPACE rastrum::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rastrum)

configure_package_config_file(cmake/rastrumConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rastrumConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rastrum)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rastrumConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rastrumConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rastrumConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rastrum)

# pkg-config: libraries in link order (dependants before dependencies).
set(RASTRUM_PC_LIBS "-lrastrum_scene -lrastrum_gltf -lrastrum_anim -lrastrum_fractal -lrastrum_geometry -lrastrum_plot -lrastrum_raster -lrastrum_halftone -lrastrum_color -lrastrum_io -lrastrum_render3d -lrastrum_core")
if(NOT BUILD_SHARED_LIBS)
  set(RASTRUM_PC_PRIVATE_LIBS "-ltinyobjloader -ltinygltf -lgif -lgmp -pthread")
  set(RASTRUM_PC_PRIVATE_REQUIRES "spng zlib libwebp libwebpmux libwebpdemux")
endif()
# Relocatable: the prefix is found from the .pc file's own place, so an installation
# moved or made with `cmake --install --prefix` still resolves.
file(RELATIVE_PATH RASTRUM_PC_PREFIX_FROM_PCDIR "${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig"
     "${CMAKE_INSTALL_PREFIX}")
string(REGEX REPLACE "/$" "" RASTRUM_PC_PREFIX_FROM_PCDIR "${RASTRUM_PC_PREFIX_FROM_PCDIR}")
configure_file(cmake/rastrum.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rastrum.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rastrum.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
