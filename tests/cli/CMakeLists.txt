fieldlab_add_qtest(test_cli SOURCES test_cli.cpp LIBS fieldlab_cli_lib)
target_compile_definitions(test_cli PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>"
                                            FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
add_dependencies(test_cli fieldlab-cli)

fieldlab_add_qtest(test_cli_bench SOURCES test_cli_bench.cpp LIBS Qt6::Gui)
target_compile_definitions(test_cli_bench PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>"
                                                  FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
add_dependencies(test_cli_bench fieldlab-cli)

# The bad-input table of issue 6: exit status and message of every kind of bad input.
fieldlab_add_qtest(test_cli_bad_input SOURCES test_cli_bad_input.cpp)
target_compile_definitions(test_cli_bad_input PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>")
add_dependencies(test_cli_bad_input fieldlab-cli)

# Hostile input, round two (issue 14): printed text, SVG as XML, outputs that are never the input,
# write errors, streaming and memory.
fieldlab_add_qtest(test_cli_hostile SOURCES test_cli_hostile.cpp LIBS fieldlab_cli_lib)
target_compile_definitions(test_cli_hostile PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>")
add_dependencies(test_cli_hostile fieldlab-cli)

# XPPAUT's .ode files: import and export-ode.
fieldlab_add_qtest(test_cli_xpp SOURCES test_cli_xpp.cpp)
target_compile_definitions(test_cli_xpp PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>")
add_dependencies(test_cli_xpp fieldlab-cli)

# Animated exports (issue 21): render --animate's GIF, WebM and MP4 read back by giflib and FFmpeg.
fieldlab_add_qtest(test_cli_animation SOURCES test_cli_animation.cpp LIBS fieldlab_cli_lib)
target_compile_definitions(test_cli_animation PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>"
                                                      FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
add_dependencies(test_cli_animation fieldlab-cli)
