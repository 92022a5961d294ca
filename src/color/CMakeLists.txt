# The CIE 1931 colour-matching functions are data (data/cie1931_2deg_1nm.csv); the build
# turns them into a C++ source, so nothing is read at run time.
set(RASTRUM_CMF_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/cie1931_2deg_table.cpp)
add_custom_command(
  OUTPUT ${RASTRUM_CMF_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/data/cie1931_2deg_1nm.csv
          -DOUTPUT=${RASTRUM_CMF_SOURCE} -DNAMESPACE=rastrum::color::detail
          -DSYMBOL=kCie1931Cmf -DCOLUMNS=4 -DFIRST_KEY=360 -DROWS=471
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_csv.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/data/cie1931_2deg_1nm.csv ${PROJECT_SOURCE_DIR}/cmake/embed_csv.cmake
  COMMENT "Embedding the CIE 1931 colour-matching functions"
  VERBATIM)
rastrum_module(color SOURCES models.cpp lab8.cpp perception.cpp cie.cpp ${RASTRUM_CMF_SOURCE}
  lab_image.cpp DEPS rastrum_core PRIVATE_DEPS Threads::Threads)
# The SIMD paths of the bulk Lab conversion give the same bits only without fused
# multiply-adds (which -march flags could otherwise bring in on one path only).
set_source_files_properties(lab_image.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
