# Script mode: installs into a scratch prefix, then builds C programs the way a user of the
# GL front end would, `cc prog.c $(pkg-config --cflags --libs rastrum-gl)` (and rastrum-glut
# when GLUT is part of the build), and runs them with the installed libraries.
# Arguments: BUILD_DIR, CC, GL_PROGRAM, GLUT_PROGRAM (empty without GLUT), WORK_DIR.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(header gl.h rastrum.h)
  if(NOT EXISTS ${prefix}/include/rastrum-gl/GL/${header})
    message(FATAL_ERROR "GL/${header} is not installed under include/rastrum-gl")
  endif()
endforeach()

find_program(PKG_CONFIG pkg-config REQUIRED)
file(GLOB pc_dirs LIST_DIRECTORIES true ${prefix}/lib*/pkgconfig ${prefix}/lib/*/pkgconfig)
list(JOIN pc_dirs ":" pc_path)
set(ENV{PKG_CONFIG_PATH} "${pc_path}")

# The loader finds the installed libraries through the folder pkg-config names.
run(${PKG_CONFIG} --variable=libdir rastrum-gl)
string(STRIP "${last_output}" libdir)
set(ENV{LD_LIBRARY_PATH} "${libdir}")

function(build_and_run package source name)
  run(${PKG_CONFIG} --cflags --libs ${package})
  string(STRIP "${last_output}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  run(${CC} -std=c99 -Wall -Werror ${SANITIZE_FLAGS} ${source} -o ${WORK_DIR}/${name} ${flags} -lm)
  set(ENV{RASTRUM_GLUT_OUTPUT} "${WORK_DIR}/${name}-%02d.png")
  set(ENV{RASTRUM_GLUT_FRAMES} 2)
  run(${WORK_DIR}/${name})
  set(last_output "${last_output}" PARENT_SCOPE)
endfunction()

build_and_run(rastrum-gl ${GL_PROGRAM} gl-program)
if(NOT last_output MATCHES "c api ok")
  message(FATAL_ERROR "the GL program printed: ${last_output}")
endif()

if(GLUT_PROGRAM)
  build_and_run(rastrum-glut ${GLUT_PROGRAM} glut-program)
  foreach(frame 00 01)
    if(NOT EXISTS ${WORK_DIR}/glut-program-${frame}.png)
      message(FATAL_ERROR "the GLUT program wrote no frame ${frame}")
    endif()
  endforeach()
  # The installed rastrum finds the installed libraries by itself.
  unset(ENV{LD_LIBRARY_PATH})
  unset(ENV{RASTRUM_GLUT_OUTPUT})
  unset(ENV{RASTRUM_GLUT_FRAMES})
  run(${prefix}/bin/rastrum run-gl ${WORK_DIR}/glut-program --frames 3 --write last
      -o ${WORK_DIR}/run-gl-%d.png)
  if(NOT last_output STREQUAL "${WORK_DIR}/run-gl-2.png\n")
    message(FATAL_ERROR "rastrum run-gl printed: ${last_output}")
  endif()
endif()
