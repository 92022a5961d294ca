# Script mode: compiles a C99 program with warnings as errors against rastrum's GL headers
# and librastrum-gl, then runs it. Arguments: CC, SOURCE, INCLUDE_DIR, LIBRARY_DIR, WORK_DIR,
# and SANITIZE_FLAGS (the sanitizer build's, empty otherwise: a program linked against
# sanitized libraries needs the runtime first).
file(MAKE_DIRECTORY ${WORK_DIR})
get_filename_component(name ${SOURCE} NAME_WE)
set(program ${WORK_DIR}/${name})
execute_process(
  COMMAND ${CC} -std=c99 -Wall -Wextra -Werror -pedantic ${SANITIZE_FLAGS} -I${INCLUDE_DIR} ${SOURCE}
          -o ${program}
          -L${LIBRARY_DIR} -lrastrum-gl -Wl,-rpath,${LIBRARY_DIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compiling ${SOURCE} failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${program} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${program} failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "${out}")
