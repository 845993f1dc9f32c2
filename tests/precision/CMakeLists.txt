# Qt Test suite of the work–precision runner: orders recovered from sweeps, failed points kept,
# one reference per run.

fieldlab_add_qtest(test_work_precision SOURCES test_work_precision.cpp)

# The order fit never states a false order: gallery scenes, closed forms, synthetic sweeps.
fieldlab_add_qtest(test_order_fit SOURCES test_order_fit.cpp)
target_compile_definitions(test_order_fit PRIVATE FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
