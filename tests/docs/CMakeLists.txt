# docs/guide.md against the program it describes: its example scenes load, its help texts are the
# ones fieldlab-cli prints, every lesson of the gallery has its picture, in order.
fieldlab_add_qtest(test_guide SOURCES test_guide.cpp)
target_compile_definitions(test_guide PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>"
                                              FIELDLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_guide fieldlab-cli)
