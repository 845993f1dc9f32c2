# The soak test of issue 6: a few thousand random problems, each under a step bound and a watchdog.
fieldlab_add_qtest(test_soak SOURCES test_soak.cpp)
set_tests_properties(test_soak PROPERTIES LABELS soak)
