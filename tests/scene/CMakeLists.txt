# The scene layer: the file format, its errors and I/O, drawn fields, the gallery of lessons, and
# how a scene runs its integrators.

set(FIELDLAB_SCENES_DIR "${PROJECT_SOURCE_DIR}/resources/scenes")

fieldlab_add_qtest(test_scene_roundtrip SOURCES test_scene_roundtrip.cpp scene_compare.h)
target_compile_definitions(test_scene_roundtrip PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_scene_errors SOURCES test_scene_errors.cpp)
target_compile_definitions(test_scene_errors PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_scene_file_io SOURCES test_scene_file_io.cpp scene_compare.h)

fieldlab_add_qtest(test_drawn_field SOURCES test_drawn_field.cpp)

fieldlab_add_qtest(test_gallery SOURCES test_gallery.cpp)
target_compile_definitions(test_gallery PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_memory_budget SOURCES test_memory_budget.cpp)
target_compile_definitions(test_memory_budget PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_scene_runs SOURCES test_scene_runs.cpp)
target_compile_definitions(test_scene_runs PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_integrator_style SOURCES test_integrator_style.cpp)

fieldlab_add_qtest(test_lesson_figures SOURCES test_lesson_figures.cpp)
target_compile_definitions(test_lesson_figures PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_xpp_import SOURCES test_xpp_import.cpp scene_compare.h)
target_compile_definitions(test_xpp_import PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_tracer_flow SOURCES test_tracer_flow.cpp)
# view.3d: read, written back, refused with its path.
fieldlab_add_qtest(test_view3d_file SOURCES test_view3d_file.cpp)
