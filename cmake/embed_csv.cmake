# Turns a numeric CSV table into a C++ source at build time, so the library carries the
# data and never reads a file at run time.
#
#   cmake -DINPUT=table.csv -DOUTPUT=table.cpp -DNAMESPACE=ns -DSYMBOL=kName
#         -DCOLUMNS=4 -DFIRST_KEY=360 -DROWS=471 -P embed_csv.cmake
#
# Lines starting with '#' are comments and a first line that starts with a letter is the
# column header; both are skipped. Every other line holds COLUMNS numbers. The first column
# is a key that must count up by one from FIRST_KEY (the table is indexed by it), the other
# columns become one row of `extern const double SYMBOL[ROWS][COLUMNS - 1]`, written with
# the CSV's own digits. The table must have exactly ROWS rows, the size the code declares.
# Anything else stops the build with the line number.
foreach(var INPUT OUTPUT NAMESPACE SYMBOL COLUMNS FIRST_KEY ROWS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "embed_csv: ${var} is not set")
  endif()
endforeach()

file(STRINGS "${INPUT}" lines)
set(number "[-+]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][-+]?[0-9]+)?")
math(EXPR value_columns "${COLUMNS} - 1")
set(rows "")
set(row_count 0)
set(line_number 0)
set(expected_key ${FIRST_KEY})
foreach(line IN LISTS lines)
  math(EXPR line_number "${line_number} + 1")
  string(STRIP "${line}" line)
  if(line STREQUAL "" OR line MATCHES "^#")
    continue()
  endif()
  if(row_count EQUAL 0 AND line MATCHES "^[A-Za-z]")
    continue()
  endif()
  string(REPLACE "," ";" fields "${line}")
  list(LENGTH fields field_count)
  if(NOT field_count EQUAL COLUMNS)
    message(FATAL_ERROR "${INPUT}:${line_number}: expected ${COLUMNS} fields, got ${field_count}")
  endif()
  list(GET fields 0 key)
  string(STRIP "${key}" key)
  if(NOT key STREQUAL "${expected_key}")
    message(FATAL_ERROR "${INPUT}:${line_number}: expected key ${expected_key}, got '${key}'")
  endif()
  list(REMOVE_AT fields 0)
  set(values "")
  foreach(field IN LISTS fields)
    string(STRIP "${field}" field)
    if(NOT field MATCHES "^${number}$")
      message(FATAL_ERROR "${INPUT}:${line_number}: '${field}' is not a number")
    endif()
    list(APPEND values "${field}")
  endforeach()
  list(JOIN values ", " joined)
  string(APPEND rows "    {${joined}},  // ${key}\n")
  math(EXPR row_count "${row_count} + 1")
  math(EXPR expected_key "${expected_key} + 1")
endforeach()

if(NOT row_count EQUAL ROWS)
  message(FATAL_ERROR "${INPUT}: ${row_count} data rows, expected ${ROWS}")
endif()
get_filename_component(input_name "${INPUT}" NAME)
set(content "// Generated from ${input_name} by cmake/embed_csv.cmake; edit the CSV, not this file.
namespace ${NAMESPACE} {
extern const double ${SYMBOL}[${row_count}][${value_columns}];
const double ${SYMBOL}[${row_count}][${value_columns}] = {
${rows}};
}  // namespace ${NAMESPACE}
")
# Only a changed table touches the output, so an unchanged one rebuilds nothing.
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" previous)
  if(previous STREQUAL content)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${content}")
