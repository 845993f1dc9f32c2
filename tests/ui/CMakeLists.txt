# The explorer window and the pictures: canvas interaction, what a change recomputes, typed
# fields, exports, the renderer's primitives and pixels, and fieldlab-cli render. The test names
# start with test_ui_ so that `ctest -R ui` runs exactly these.

set(FIELDLAB_SCENES_DIR "${PROJECT_SOURCE_DIR}/resources/scenes")

fieldlab_add_qtest(test_ui_canvas_interaction SOURCES test_canvas_interaction.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_recompute SOURCES test_recompute.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_compute_engine SOURCES test_compute_engine.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_expression_editing SOURCES test_expression_editing.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_step_size_editor SOURCES test_step_size_editor.cpp LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_view_range_editor SOURCES test_view_range_editor.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_stability_warning SOURCES test_stability_warning.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_scene_recovery SOURCES test_scene_recovery.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_export_size_dialog SOURCES test_export_size_dialog.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_exports SOURCES test_exports.cpp ui_support.h LIBS fieldlab_widgets)
# The window's Export Animation against render --animate's file.
target_compile_definitions(test_ui_exports PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>")
add_dependencies(test_ui_exports fieldlab-cli)

fieldlab_add_qtest(test_ui_plots SOURCES test_plots.cpp LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_analysis_dock SOURCES test_analysis_dock.cpp ui_support.h LIBS fieldlab_widgets)
fieldlab_add_qtest(test_ui_analysis_dock_size SOURCES test_analysis_dock_size.cpp LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_render_pixels SOURCES test_render_pixels.cpp LIBS fieldlab_render)
fieldlab_add_qtest(test_ui_flow_render SOURCES test_flow_render.cpp LIBS fieldlab_render)
fieldlab_add_qtest(test_ui_flow_window SOURCES test_flow_window.cpp ui_support.h LIBS fieldlab_widgets)
fieldlab_add_qtest(test_ui_scene_marks SOURCES test_scene_marks.cpp LIBS fieldlab_widgets)
target_compile_definitions(test_ui_scene_marks PRIVATE FIELDLAB_SCENES_DIR="${PROJECT_SOURCE_DIR}/resources/scenes")

# The accuracy-vs-cost picture fieldlab-cli bench --plot draws (render/cost_plot.h), without widgets.
fieldlab_add_qtest(test_ui_cost_plot SOURCES test_cost_plot.cpp recording_device.h LIBS fieldlab_render)

fieldlab_add_qtest(test_ui_renderer SOURCES test_renderer.cpp recording_device.h LIBS fieldlab_render)
target_compile_definitions(test_ui_renderer PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

# Strokes painted band by band on several threads paint one painter's picture (render/stroke_list.h).
fieldlab_add_qtest(test_ui_stroke_list SOURCES test_stroke_list.cpp LIBS fieldlab_render)

# The canvas's kept layers paint the renderer's picture pixel for pixel (render/layer_cache.h).
fieldlab_add_qtest(test_ui_layer_cache SOURCES test_layer_cache.cpp LIBS fieldlab_render)
target_compile_definitions(test_ui_layer_cache PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_ui_render_cli SOURCES test_render_cli.cpp LIBS fieldlab_render)
target_compile_definitions(test_ui_render_cli PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>"
                                                      FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")
add_dependencies(test_ui_render_cli fieldlab-cli)

fieldlab_add_qtest(test_ui_phase_render SOURCES test_ui_phase_render.cpp recording_device.h LIBS fieldlab_render)
target_compile_definitions(test_ui_phase_render PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

# Equal scales: a circle drawn round in the canvas, presentation mode, exports and render.
fieldlab_add_qtest(test_ui_equal_aspect SOURCES test_equal_aspect.cpp ui_support.h LIBS fieldlab_widgets)
target_compile_definitions(test_ui_equal_aspect PRIVATE FIELDLAB_CLI_PATH="$<TARGET_FILE:fieldlab-cli>"
                                                        FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")
add_dependencies(test_ui_equal_aspect fieldlab-cli)

fieldlab_add_qtest(test_ui_phase_window SOURCES test_ui_phase_window.cpp ui_support.h LIBS fieldlab_widgets)
fieldlab_add_qtest(test_ui_time_series_dock SOURCES test_time_series_dock.cpp ui_support.h LIBS fieldlab_widgets)

# The French translation complete (lupdate over the sources against resources/translations/*.ts),
# the gallery's texts listed, the catalogues loaded, the window in French, fieldlab --lang.
fieldlab_add_qtest(test_ui_translations SOURCES test_translations.cpp ui_support.h LIBS fieldlab_widgets)
target_include_directories(test_ui_translations PRIVATE ${PROJECT_SOURCE_DIR}/resources/translations)
target_compile_definitions(test_ui_translations PRIVATE FIELDLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                        FIELDLAB_LUPDATE="${FIELDLAB_LUPDATE}"
                                                        FIELDLAB_CMAKE="${CMAKE_COMMAND}"
                                                        FIELDLAB_APP="$<TARGET_FILE:fieldlab>")
add_dependencies(test_ui_translations fieldlab)

fieldlab_add_qtest(test_ui_presentation SOURCES test_presentation.cpp recording_device.h ui_support.h LIBS fieldlab_widgets)
target_compile_definitions(test_ui_presentation PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

fieldlab_add_qtest(test_ui_undo SOURCES test_undo.cpp ui_support.h LIBS fieldlab_widgets)

fieldlab_add_qtest(test_ui_files SOURCES test_files.cpp ui_support.h LIBS fieldlab_widgets)

# A method picked in a row takes its default mode, by the scene files' and the CLI's rule.
fieldlab_add_qtest(test_ui_integrators_panel SOURCES test_integrators_panel.cpp ui_support.h LIBS fieldlab_widgets)
fieldlab_add_qtest(test_ui_field_editor SOURCES test_field_editor.cpp ui_support.h LIBS fieldlab_widgets)

# The scene document alone, without a window: change signals by kind, undo/redo, the modified
# mark by revision, recovery, refused edits.
fieldlab_add_qtest(test_ui_scene_document SOURCES test_scene_document.cpp LIBS fieldlab_widgets)

# Curves that lie on one another on screen: the rule, and the lessons' legends that say so.
fieldlab_add_qtest(test_ui_curve_coincidence SOURCES test_curve_coincidence.cpp recording_device.h LIBS fieldlab_render)
target_compile_definitions(test_ui_curve_coincidence PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

# Labels on the plot placed apart: the placer, and the pendulum's period labels at two sizes.
fieldlab_add_qtest(test_ui_label_placement SOURCES test_label_placement.cpp recording_device.h LIBS fieldlab_render)
target_compile_definitions(test_ui_label_placement PRIVATE FIELDLAB_SCENES_DIR="${FIELDLAB_SCENES_DIR}")

# The 3-D view's camera (render/camera3d.h) and picture: closed-form projections, rotations,
# equal scales, the centre's plane, pixels and SVG.
fieldlab_add_qtest(test_ui_camera3d SOURCES test_camera3d.cpp LIBS fieldlab_render)
# The canvas on a 3-D view: drag, wheel, keys and a seed click on the centre's plane.
fieldlab_add_qtest(test_ui_canvas3d SOURCES test_canvas3d.cpp ui_support.h LIBS fieldlab_widgets)
