# Installs the OpenGL 1.x front end: the headers under <prefix>/include/rastrum-gl/GL (so
# they never replace the system's GL/gl.h), the shared libraries that are part of the
# build, and one pkg-config file per library. Uses RASTRUM_PC_PREFIX_FROM_PCDIR from
# RastrumInstall.cmake, so the .pc files are relocatable like rastrum.pc.
if(NOT TARGET rastrum_gl_shared)
  return()
endif()

install(DIRECTORY include/rastrum-gl/GL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rastrum-gl)

set(rastrum_gl_front_end rastrum-gl rastrum_gl_shared)
if(TARGET rastrum_glu_shared)
  list(APPEND rastrum_gl_front_end rastrum-glu rastrum_glu_shared)
endif()
if(TARGET rastrum_glut_shared)
  list(APPEND rastrum_gl_front_end rastrum-glut rastrum_glut_shared)
endif()

while(rastrum_gl_front_end)
  list(POP_FRONT rastrum_gl_front_end pc_name library_target)
  install(TARGETS ${library_target}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  configure_file(cmake/${pc_name}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${pc_name}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc_name}.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endwhile()
