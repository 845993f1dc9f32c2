#include "offscreen_application.h"

#include <QApplication>

namespace fieldlab::cli {

std::unique_ptr<QGuiApplication> makeOffscreenApplication(bool widgets)
{
    if (QGuiApplication::instance() != nullptr)
        return nullptr;
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "fieldlab-cli";
    static char *argv[] = {name, nullptr};
    if (widgets)
        return std::make_unique<QApplication>(argc, argv);
    return std::make_unique<QGuiApplication>(argc, argv);
}

} // namespace fieldlab::cli
