# The particle layer: point masses, springs, drag, field forces and ground impacts, held to closed
# forms (projectile, spring period, bounce times), to finite differences (the analytic Jacobians),
# and to the dense implicit methods (the reduced second-order form); plus particle scene files.

set(FIELDLAB_SCENES_DIR "${PROJECT_SOURCE_DIR}/resources/scenes")

fieldlab_add_qtest(test_particle_projectile SOURCES test_particle_projectile.cpp particle_support.h)
