# fieldlab_widgets: the window, the canvas and the panels (Qt Widgets).
find_package(QCustomPlotQt6 REQUIRED)
qt_add_library(fieldlab_widgets STATIC
  compute_engine.h compute_engine.cpp
  canvas_widget.h canvas_widget.cpp
  integrators_panel.h integrators_panel.cpp
  step_size_editor.h step_size_editor.cpp
  view_range_editor.h view_range_editor.cpp
  number_edit.h number_edit.cpp
  export_size_dialog.h export_size_dialog.cpp
  animation_export_dialog.h animation_export_dialog.cpp
  size_row.h size_row.cpp
  scene_recovery.h scene_recovery.cpp
  window_settings.h window_settings.cpp
  scene_panel.h scene_panel.cpp
  jacobian_view.h jacobian_view.cpp
  scene_document.h scene_document.cpp
  scene_file_controller.h scene_file_controller.cpp
  runs_csv.h runs_csv.cpp
  scene_thumbnail.h scene_thumbnail.cpp
  animation_clock.h animation_clock.cpp
  scene_commands.h scene_commands.cpp
  main_window.h main_window.cpp
  plots/analysis_plot.h plots/analysis_plot.cpp
  plots/accuracy_cost_plot.h plots/accuracy_cost_plot.cpp
  plots/convergence_plot.h plots/convergence_plot.cpp
  plots/trajectory_error_plot.h plots/trajectory_error_plot.cpp
  plots/step_size_plot.h plots/step_size_plot.cpp
  plots/invariant_drift_plot.h plots/invariant_drift_plot.cpp
  plots/stability_region_plot.h plots/stability_region_plot.cpp
  plots/work_precision_curves.h plots/work_precision_curves.cpp
  analysis_dock.h analysis_dock.cpp
  phase_analysis.h phase_analysis.cpp
  plots/time_series_plot.h plots/time_series_plot.cpp
  time_series_dock.h time_series_dock.cpp
  translations.h translations.cpp
  key_bindings.h
  lesson_overlay.h lesson_overlay.cpp
  presentation_mode.h presentation_mode.cpp
  shortcuts_dialog.h shortcuts_dialog.cpp
  flow_controller.h flow_controller.cpp
)
set_target_properties(fieldlab_widgets PROPERTIES AUTOMOC ON)
target_include_directories(fieldlab_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fieldlab_widgets PUBLIC fieldlab_render Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6)
# Qt Widgets and QCustomPlot parsed once for the library's thirty files instead of once each.
target_precompile_headers(fieldlab_widgets PRIVATE <QtWidgets> <qcustomplot.h>
                          <algorithm> <cmath> <memory> <optional> <string> <vector>)
# The analysis dock computes its plots with QtConcurrent.
target_link_libraries(fieldlab_widgets PRIVATE Qt6::Concurrent fieldlab::warnings)
fieldlab_unity_build(fieldlab_widgets)

# The gallery, compiled in: the window opens its first lesson without any file.
file(GLOB gallery CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/scenes/*.json)
qt_add_resources(fieldlab_widgets gallery
  PREFIX "/"
  BASE ${PROJECT_SOURCE_DIR}/resources
  FILES ${gallery})

# The French translation (and the English plural forms), compiled in.
include(${PROJECT_SOURCE_DIR}/resources/translations/translations.cmake)
