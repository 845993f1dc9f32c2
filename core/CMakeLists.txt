# fieldlab_core: the numerical library. C++20, Eigen, muparser and GiNaC; no Qt, no drawing.
add_library(fieldlab_core
  src/system.cpp
  src/second_order_system.cpp
  src/evaluator.cpp
  src/tolerance.cpp
  src/step_controller.cpp
  src/butcher_tableau.cpp
  src/explicit_rk.cpp
  src/embedded_rk.cpp
  src/step_doubling.cpp
  src/newton.cpp
  src/implicit_one_stage.cpp
  src/radau5.cpp
  src/method_registry.cpp
  src/methods.cpp
  src/frame_sampler.cpp
  src/event_locator.cpp
  src/output_policy.cpp
  src/controlled_stepper.cpp
  src/initial_step.cpp
  src/run_report.cpp
  src/run_validation.cpp
  src/integrator.cpp
  src/zeno_guard.cpp
  src/presets.cpp
  src/expression_system.cpp
  src/symbolic_jacobian.cpp
  src/drawn_field.cpp
  src/scene.cpp
  src/scene_file.cpp
  src/field_codec.cpp
  src/particles_codec.cpp
  src/integrator_codec.cpp
  src/scene_solver.cpp
  src/particle_system.cpp
  src/reduced_implicit.cpp
  src/reference_solution.cpp
  src/equilibria.cpp
  src/contour.cpp
  src/nullclines.cpp
  src/closed_orbit.cpp
  src/both_directions.cpp
  src/work_precision.cpp
  src/stability_function.cpp
  src/invariant.cpp
  src/output_file.cpp
)
add_library(fieldlab::core ALIAS fieldlab_core)
target_include_directories(fieldlab_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# nlohmann_json is header-only: it reads scene files and adds nothing to the link.
target_link_libraries(fieldlab_core PUBLIC Eigen3::Eigen
  PRIVATE fieldlab::warnings muparser::muparser nlohmann_json::nlohmann_json PkgConfig::GiNaC)
set_target_properties(fieldlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The small-state kernels of explicit_rk.cpp (n ≤ 4) are scalar loops on purpose: the field writes a
# stage component by component, and a vectorised read of it as one packet stalls on store
# forwarding. Eigen's own (intrinsic) vectorisation of the general path is not affected.
set_source_files_properties(src/explicit_rk.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize;-fno-tree-loop-vectorize>;$<$<CXX_COMPILER_ID:Clang>:-fno-slp-vectorize;-fno-vectorize>")
