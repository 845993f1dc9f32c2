# Qt Test suites of the numerical core: one executable per idea, each asserting measured numbers
# against the theory of METHODS.md. They are appless (the core has no Qt) and fast.

fieldlab_add_qtest(test_orders SOURCES test_orders.cpp support.h)
fieldlab_add_qtest(test_geometric SOURCES test_geometric.cpp support.h)
fieldlab_add_qtest(test_stability SOURCES test_stability.cpp support.h)
fieldlab_add_qtest(test_adaptive SOURCES test_adaptive.cpp support.h)
fieldlab_add_qtest(test_dop853 SOURCES test_dop853.cpp support.h)
fieldlab_add_qtest(test_stiff SOURCES test_stiff.cpp support.h)
fieldlab_add_qtest(test_rosenbrock SOURCES test_rosenbrock.cpp support.h)
fieldlab_add_qtest(test_multistep SOURCES test_multistep.cpp support.h)
fieldlab_add_qtest(test_faults SOURCES test_faults.cpp support.h)
fieldlab_add_qtest(test_expressions SOURCES test_expressions.cpp support.h)
fieldlab_add_qtest(test_expression_names SOURCES test_expression_names.cpp)
fieldlab_add_qtest(test_expression_program SOURCES test_expression_program.cpp support.h)
# The differential test evaluates every expression with a muparser parser of its own as well.
target_link_libraries(test_expression_program PRIVATE muparser::muparser)
# … and translates parsers of its own that define functions (ExpressionProgram, internal to fieldlab_fields).
target_include_directories(test_expression_program PRIVATE ${PROJECT_SOURCE_DIR}/core/fields/src)
fieldlab_add_qtest(test_frames SOURCES test_frames.cpp support.h)
fieldlab_add_qtest(test_evaluations SOURCES test_evaluations.cpp support.h)
fieldlab_add_qtest(test_jacobians SOURCES test_jacobians.cpp support.h)
target_compile_definitions(test_jacobians PRIVATE FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")
fieldlab_add_qtest(test_orthant SOURCES test_orthant.cpp support.h)
fieldlab_add_qtest(test_built_method SOURCES test_built_method.cpp run_comparison.h support.h
                   ${PROJECT_SOURCE_DIR}/tests/bench/alloc_counter.cpp)
target_include_directories(test_built_method PRIVATE ${PROJECT_SOURCE_DIR}/tests/bench)
fieldlab_add_qtest(test_conjugate_gradient SOURCES test_conjugate_gradient.cpp)
fieldlab_add_qtest(test_sparse_assembly SOURCES test_sparse_assembly.cpp)
fieldlab_add_qtest(test_step_kernel SOURCES test_step_kernel.cpp run_comparison.h support.h)
