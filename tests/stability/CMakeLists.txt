# Qt Test suites of linear stability and invariants: R(z) of every method against its stepper and
# theory, the stability regions and real-axis limits, conserved quantities and their scene key.

fieldlab_add_qtest(test_stability_function SOURCES test_stability_function.cpp)

fieldlab_add_qtest(test_invariants SOURCES test_invariants.cpp)
target_compile_definitions(test_invariants PRIVATE FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
