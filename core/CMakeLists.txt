# fieldlab_core: the numerical library. C++20, Eigen, muparser and GiNaC; no Qt, no drawing.
#
# It is six static libraries, one folder each, every folder holding its public headers
# (include/fieldlab/) and its sources (src/). A library sees the headers of the libraries it links
# and no others, so a layer that includes one above it does not compile:
#
#   ode        the system, its evaluator and counters, steppers' interface, controller, Newton, tableaus
#   methods    the steppers, the method registry, stability functions          (links ode)
#   integrate  integrate(): controlled steps, first step, events, output, reports (links methods)
#   fields     presets, typed expressions and their symbolic Jacobian, drawn fields (links ode)
#   analysis   equilibria, nullclines, closed orbits, work–precision sweeps     (links integrate)
#   scene      scenes, particles and their effects, scene files, scene solving, what a scene displays
#              (phase portrait, solution)                       (links fields, integrate, analysis)
#
# fieldlab::core is all of them, what the programs, the interface and the tests link.

# fieldlab_core_library(NAME SOURCES file... [PUBLIC lib...] [PRIVATE lib...]): the library
# fieldlab_NAME from NAME/src/, its headers in NAME/include/.
function(fieldlab_core_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${name}/src/)
  add_library(fieldlab_${name} STATIC ${ARG_SOURCES})
  add_library(fieldlab::${name} ALIAS fieldlab_${name})
  target_include_directories(fieldlab_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>)
  target_link_libraries(fieldlab_${name} PUBLIC ${ARG_PUBLIC} PRIVATE fieldlab::warnings ${ARG_PRIVATE})
  set_target_properties(fieldlab_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  fieldlab_unity_build(fieldlab_${name})
  # "name:dep,dep" for tests/check_core_layers.cmake, which checks every include against it.
  set(layers ${ARG_PUBLIC} ${ARG_PRIVATE})
  list(FILTER layers INCLUDE REGEX "^fieldlab::")
  list(TRANSFORM layers REPLACE "^fieldlab::" "")
  list(JOIN layers "," layers)
  set_property(GLOBAL APPEND PROPERTY FIELDLAB_CORE_LAYERS "${name}:${layers}")
endfunction()

fieldlab_core_library(ode
  SOURCES system.cpp second_order_system.cpp evaluator.cpp tolerance.cpp step_controller.cpp
          butcher_tableau.cpp newton.cpp frame_sampler.cpp zeno_guard.cpp contour.cpp sparse_assembly.cpp
          conjugate_gradient.cpp
  PUBLIC Eigen3::Eigen)

fieldlab_core_library(methods
  SOURCES explicit_rk.cpp embedded_rk.cpp step_doubling.cpp implicit_one_stage.cpp radau5.cpp
          reduced_implicit.cpp method_registry.cpp methods.cpp stability_function.cpp geometric.cpp
          gauss_legendre.cpp adams.cpp
          rosenbrock.cpp
          multistep.cpp
  PUBLIC fieldlab::ode)
# The small-state kernels of explicit_rk.cpp (n ≤ 4) are scalar loops on purpose: the field writes a
# stage component by component, and a vectorised read of it as one packet stalls on store
# forwarding. So does the Rosenbrock step's LU substitution (small_lu.h): each row's sum reads the
# components just solved, two at a time once paired. Eigen's own (intrinsic) vectorisation of the
# general path is not affected.
set(FIELDLAB_SCALAR_KERNEL_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU>:-fno-tree-slp-vectorize;-fno-tree-loop-vectorize>;$<$<CXX_COMPILER_ID:Clang>:-fno-slp-vectorize;-fno-vectorize>")
set_source_files_properties(methods/src/explicit_rk.cpp methods/src/rosenbrock.cpp PROPERTIES COMPILE_OPTIONS "${FIELDLAB_SCALAR_KERNEL_OPTIONS}")

fieldlab_core_library(integrate
  SOURCES controlled_stepper.cpp initial_step.cpp event_locator.cpp output_policy.cpp
          run_report.cpp run_validation.cpp integrator.cpp reference_solution.cpp
          both_directions.cpp
  PUBLIC fieldlab::methods)

fieldlab_core_library(fields
  SOURCES presets.cpp expression_system.cpp expression_program.cpp program_steps.cpp symbolic_jacobian.cpp
          drawn_field.cpp plane_field.cpp expression_names.cpp
  PUBLIC fieldlab::ode
  PRIVATE muparser::muparser PkgConfig::GiNaC)
# ExpressionSystem::Impl holds types of the file's anonymous namespace, which GCC refuses
# (-Wsubobject-linkage) in any file but the one compiled.
set_source_files_properties(fields/src/expression_system.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The program gives muparser's numbers bit for bit only if no multiply-add is contracted into an
# FMA where muparser's is not (GCC contracts by default wherever the target has FMA: -march, aarch64).
set_source_files_properties(fields/src/expression_program.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# The presets instantiate the explicit methods' compiled steps (step_kernel.h) with their f inline:
# the stages then live in registers, and the SLP vectoriser pairs two of them through the stack (two
# 8-byte stores read back as one 16-byte load, which stalls on store forwarding: 38 % of an RK4
# rotation step under perf). Scalar code is what the kernels are written for; so are the typed
# fields' (program_steps.cpp), whose program writes each stage component by component.
set_source_files_properties(fields/src/presets.cpp fields/src/program_steps.cpp PROPERTIES COMPILE_OPTIONS
  "${FIELDLAB_SCALAR_KERNEL_OPTIONS}")

fieldlab_core_library(analysis
  SOURCES equilibria.cpp nullclines.cpp closed_orbit.cpp work_precision.cpp order_fit.cpp streamlines.cpp
          trajectory_error.cpp stability_check.cpp
  PUBLIC fieldlab::integrate)

# nlohmann_json is header-only: it reads scene files and adds nothing to the link.
fieldlab_core_library(scene
  SOURCES scene.cpp scene_file.cpp field_codec.cpp particles_codec.cpp integrator_codec.cpp
          scene_solver.cpp particle_system.cpp invariant.cpp output_file.cpp phase_portrait.cpp
          scene_solution.cpp integrator_style.cpp ballistic_flight.cpp xpp_expression.cpp xpp_import.cpp
          xpp_export.cpp
          tracer_flow.cpp
  PUBLIC fieldlab::fields fieldlab::integrate fieldlab::analysis
  PRIVATE nlohmann_json::nlohmann_json)

add_library(fieldlab_core INTERFACE)
add_library(fieldlab::core ALIAS fieldlab_core)
target_link_libraries(fieldlab_core INTERFACE
  fieldlab::ode fieldlab::methods fieldlab::integrate fieldlab::fields fieldlab::analysis fieldlab::scene)
