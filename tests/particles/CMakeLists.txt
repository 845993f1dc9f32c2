# The particle layer: point masses, springs, drag, field forces and ground impacts, held to closed
# forms (projectile, spring period, bounce times), to finite differences (the analytic Jacobians),
# and to the dense implicit methods (the reduced second-order form); plus particle scene files.

set(FIELDLAB_SCENES_DIR "${PROJECT_SOURCE_DIR}/resources/scenes")

fieldlab_add_qtest(test_particle_projectile SOURCES test_particle_projectile.cpp particle_support.h)
fieldlab_add_qtest(test_particle_springs SOURCES test_particle_springs.cpp particle_support.h)
fieldlab_add_qtest(test_particle_stiff_chain SOURCES test_particle_stiff_chain.cpp particle_support.h)
target_compile_definitions(test_particle_stiff_chain PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")
fieldlab_add_qtest(test_particle_bounce SOURCES test_particle_bounce.cpp particle_support.h)
# The bouncing ball's closed form (ballistic_flight.h): the formula, a tight dopri5 run, the lesson.
fieldlab_add_qtest(test_particle_ballistic_flight SOURCES test_ballistic_flight.cpp particle_support.h)
target_compile_definitions(test_particle_ballistic_flight PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")
fieldlab_add_qtest(test_particle_reduced SOURCES test_particle_reduced.cpp particle_support.h)
fieldlab_add_qtest(test_particle_scene_file SOURCES test_particle_scene_file.cpp particle_support.h)
target_compile_definitions(test_particle_scene_file PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")
# radau5's sparse path: against the dense one, its order, and a 19,881-particle cloth under ulimit -v.
fieldlab_add_qtest(test_particle_radau5 SOURCES test_particle_radau5.cpp particle_support.h)
target_compile_definitions(test_particle_radau5 PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>")
add_dependencies(test_particle_radau5 fieldlab-cli)
# The wind effect: its closed form (terminal velocity), drag at still air, its Jacobian, its file.
fieldlab_add_qtest(test_particle_wind SOURCES test_particle_wind.cpp particle_support.h)
# Particles in 3-D ("dimension": 3): projectile, a tilted ground's apexes, momentum, the cloth, bad
# input, and 2-D scenes saved byte for byte as before (data/: a golden file of the 2-D saver).
fieldlab_add_qtest(test_particle_3d SOURCES test_particle_3d.cpp particle_support.h)
target_compile_definitions(test_particle_3d PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}"
  FIELDLAB_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/scene"
  FIELDLAB_PARTICLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
