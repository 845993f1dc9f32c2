# Qt Test suite of the work–precision runner: orders recovered from sweeps, failed points kept,
# one reference per run.

fieldlab_add_qtest(test_work_precision SOURCES test_work_precision.cpp)
