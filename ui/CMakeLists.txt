# fieldlab_render: QtGui only. Paints a scene, and the accuracy-vs-cost picture, on any QPaintDevice
# (widget, QImage, SVG, PDF).
add_library(fieldlab_render STATIC
  render/view_transform.cpp
  render/axis_ticks.cpp
  render/scene_renderer.cpp
  render/scene_renderer_3d.cpp
  render/camera3d.h render/camera3d.cpp
  render/render_input.h render/render_input.cpp
  render/scene_export.cpp
  render/run_status_label.h render/run_status_label.cpp
  render/gallery_text.h
  render/cost_plot.h render/cost_plot.cpp
  render/integrator_pen.h render/integrator_pen.cpp
  render/curve_coincidence.h render/curve_coincidence.cpp
  render/layer_cache.h render/layer_cache.cpp
  render/label_placement.h render/label_placement.cpp
  render/scene_marks.h render/scene_marks.cpp
  render/animation_writer.h render/animation_writer.cpp render/gif_writer.cpp render/video_writer.cpp
  render/animation_export.h render/animation_export.cpp
  render/flow_painter.h render/flow_painter.cpp
  render/paint_threads.h render/paint_threads.cpp
  render/stroke_list.h render/stroke_list.cpp
)
# Animated exports: FFmpeg's libraries (WebM, MP4) by pkg-config; giflib, which Debian 12 ships
# without a .pc file, by its header and library. PUBLIC: the suites read the files back with them.
pkg_check_modules(FFmpeg REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_path(GIF_INCLUDE_DIR gif_lib.h REQUIRED)
find_library(GIF_LIBRARY gif REQUIRED)
add_library(fieldlab_giflib INTERFACE)
target_include_directories(fieldlab_giflib SYSTEM INTERFACE ${GIF_INCLUDE_DIR})
target_link_libraries(fieldlab_giflib INTERFACE ${GIF_LIBRARY})
add_library(fieldlab::giflib ALIAS fieldlab_giflib)

target_include_directories(fieldlab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fieldlab_render PUBLIC fieldlab::core Qt6::Gui Qt6::Svg PkgConfig::FFmpeg fieldlab::giflib PRIVATE fieldlab::warnings)
fieldlab_unity_build(fieldlab_render)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/CMakeLists.txt)
  add_subdirectory(widgets)
endif()
