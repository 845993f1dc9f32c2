#pragma once
// Drawing from the command line needs a Qt application, and it a platform: offscreen, so that no
// display is needed.

#include <QGuiApplication>

#include <memory>

namespace fieldlab::cli {

/// A QApplication when widgets are drawn (QCustomPlot's plots), else a QGuiApplication; nullptr
/// when an application exists already (the tests').
std::unique_ptr<QGuiApplication> makeOffscreenApplication(bool widgets);

} // namespace fieldlab::cli
