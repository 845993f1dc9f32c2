# Phase-plane analysis of the core: equilibria and their manifolds, nullclines, closed orbits.

fieldlab_add_qtest(test_analysis_equilibria SOURCES test_equilibria.cpp)
fieldlab_add_qtest(test_analysis_nullclines SOURCES test_nullclines.cpp)
fieldlab_add_qtest(test_analysis_closed_orbit SOURCES test_closed_orbit.cpp)
fieldlab_add_qtest(test_analysis_both_directions SOURCES test_both_directions.cpp)
