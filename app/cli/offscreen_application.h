#pragma once
// Drawing from the command line needs a Qt application, and it a platform: offscreen, so that no
// display is needed. A QGuiApplication: the pictures are QtGui's (fieldlab_render), never widgets.

#include <QGuiApplication>

#include <memory>

namespace fieldlab::cli {

/// A QGuiApplication on the offscreen platform; nullptr when an application exists already (the tests').
std::unique_ptr<QGuiApplication> makeOffscreenApplication();

} // namespace fieldlab::cli
