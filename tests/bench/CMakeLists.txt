# Benchmark programs. They measure; they never assert a timing. Their ctest entries (label "bench")
# only prove that they run.

# fieldlab-bench-steppers: ns per step of every method of the catalogue, compiled vs typed fields,
# raw stepper loop vs the full integrate() path. Goes to build/bin (CMAKE_RUNTIME_OUTPUT_DIRECTORY).
add_executable(fieldlab-bench-steppers bench_steppers.cpp alloc_counter.cpp)
target_link_libraries(fieldlab-bench-steppers PRIVATE fieldlab::core fieldlab::warnings)
target_compile_definitions(fieldlab-bench-steppers PRIVATE
  FIELDLAB_BENCH_BUILD_TYPE="$<IF:$<BOOL:$<CONFIG>>,$<CONFIG>,unknown>")

add_test(NAME bench_steppers_smoke COMMAND fieldlab-bench-steppers --quick)
set_tests_properties(bench_steppers_smoke PROPERTIES LABELS bench TIMEOUT 120)

# fieldlab-bench-cloth: ms per implicit-euler step of square cloths (16² … 128² particles) in the
# reduced sparse form, full and linearized Newton, the time split by phase, the growth exponent, and
# the dense path on the small sizes for comparison.
add_executable(fieldlab-bench-cloth bench_cloth.cpp alloc_counter.cpp)
target_link_libraries(fieldlab-bench-cloth PRIVATE fieldlab::core fieldlab::warnings)
target_compile_definitions(fieldlab-bench-cloth PRIVATE
  FIELDLAB_BENCH_BUILD_TYPE="$<IF:$<BOOL:$<CONFIG>>,$<CONFIG>,unknown>"
  FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")

add_test(NAME bench_cloth_smoke COMMAND fieldlab-bench-cloth --quick)
set_tests_properties(bench_cloth_smoke PROPERTIES LABELS bench TIMEOUT 120)

# fieldlab-bench-ui: how fast the window answers — a moved seed until the repaint that shows it (on
# the default scene), a full recompute of 100 seeds × 6 integrators through ComputeEngine, and
# SceneRenderer::paint of 1,000 trajectories at 1920×1080. Runs on the offscreen platform.
add_executable(fieldlab-bench-ui bench_ui.cpp)
target_link_libraries(fieldlab-bench-ui PRIVATE fieldlab_widgets fieldlab::core)
target_compile_definitions(fieldlab-bench-ui PRIVATE
  FIELDLAB_BENCH_BUILD_TYPE="$<IF:$<BOOL:$<CONFIG>>,$<CONFIG>,unknown>")

add_test(NAME bench_ui_smoke COMMAND fieldlab-bench-ui --quick)
set_tests_properties(bench_ui_smoke PROPERTIES LABELS bench TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# fieldlab-bench-peers (peers/): FieldLab against Boost.Odeint, GSL odeiv2 and SUNDIALS CVODE on the
# same problems. Configured only when the three are installed, built only on request (its target is
# EXCLUDE_FROM_ALL), no ctest entry: ./test.sh never builds or runs it (peers/run.sh does).
option(FIELDLAB_BUILD_PEERS "Configure tests/bench/peers when Boost, GSL and SUNDIALS are installed" ON)
if(FIELDLAB_BUILD_PEERS)
  add_subdirectory(peers)
endif()
