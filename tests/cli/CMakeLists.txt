fieldlab_add_qtest(test_cli SOURCES test_cli.cpp LIBS fieldlab_cli_lib)
target_compile_definitions(test_cli PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>")
add_dependencies(test_cli fieldlab-cli)
