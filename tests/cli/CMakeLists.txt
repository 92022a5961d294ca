# The CLI tests run the built program; its path comes in as a compile definition.
rastrum_test(cli_tests SOURCES cli_test.cpp LIBS rastrum::io)
target_compile_definitions(cli_tests PRIVATE RASTRUM_CLI_PATH="$<TARGET_FILE:rastrum_cli>")
add_dependencies(cli_tests rastrum_cli)
