# Phase-plane analysis of the core: equilibria and their manifolds, nullclines, closed orbits,
# streamlines, and a run's error along its reference.

fieldlab_add_qtest(test_analysis_equilibria SOURCES test_equilibria.cpp)
fieldlab_add_qtest(test_analysis_equilibria_degenerate SOURCES test_equilibria_degenerate.cpp)
fieldlab_add_qtest(test_analysis_nullclines SOURCES test_nullclines.cpp)
fieldlab_add_qtest(test_analysis_closed_orbit SOURCES test_closed_orbit.cpp)
fieldlab_add_qtest(test_analysis_both_directions SOURCES test_both_directions.cpp)
fieldlab_add_qtest(test_analysis_streamlines SOURCES test_streamlines.cpp)
fieldlab_add_qtest(test_analysis_trajectory_error SOURCES test_trajectory_error.cpp)

# analyze through the fieldlab-cli process, as tests/cli runs the other commands.
fieldlab_add_qtest(test_analysis_cli SOURCES test_analyze_cli.cpp)
target_compile_definitions(test_analysis_cli PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>"
                           FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
add_dependencies(test_analysis_cli fieldlab-cli)
fieldlab_add_qtest(test_analysis_stability_check SOURCES test_stability_check.cpp)
target_compile_definitions(test_analysis_stability_check PRIVATE FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
