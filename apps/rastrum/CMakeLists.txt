find_package(CLI11 REQUIRED)
# One file per subcommand; main.cpp parses the command line and dispatches.
add_executable(rastrum_cli main.cpp progress.cpp render_command.cpp clip_command.cpp
                           clip_line_command.cpp color_command.cpp dither_command.cpp
                           ifs_command.cpp run_gl_command.cpp)
set_target_properties(rastrum_cli PROPERTIES OUTPUT_NAME rastrum)
target_compile_definitions(rastrum_cli PRIVATE RASTRUM_VERSION="${PROJECT_VERSION}")
# run-gl looks for librastrum-gl beside the program: <prefix>/lib or <prefix>/<libdir>.
target_compile_definitions(rastrum_cli PRIVATE RASTRUM_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(rastrum_cli PRIVATE rastrum::rastrum CLI11::CLI11)
rastrum_warnings(rastrum_cli)
