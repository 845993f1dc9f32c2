# Phase-plane analysis of the core: equilibria and their manifolds, nullclines, closed orbits.

fieldlab_add_qtest(test_analysis_equilibria SOURCES test_equilibria.cpp)
