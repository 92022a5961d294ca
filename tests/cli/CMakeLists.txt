# The CLI tests run the built program; its path comes in as a compile definition.
rastrum_test(cli_tests SOURCES cli_test.cpp LIBS rastrum::io)
target_compile_definitions(cli_tests PRIVATE RASTRUM_CLI_PATH="$<TARGET_FILE:rastrum_cli>")
add_dependencies(cli_tests rastrum_cli)
rastrum_test(clip_cli_tests SOURCES clip_cli_test.cpp LIBS rastrum::geometry)
target_compile_definitions(clip_cli_tests PRIVATE RASTRUM_CLI_PATH="$<TARGET_FILE:rastrum_cli>")
add_dependencies(clip_cli_tests rastrum_cli)
