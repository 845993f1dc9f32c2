#include "offscreen_application.h"

namespace fieldlab::cli {

std::unique_ptr<QGuiApplication> makeOffscreenApplication()
{
    if (QGuiApplication::instance() != nullptr)
        return nullptr;
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "fieldlab-cli";
    static char *argv[] = {name, nullptr};
    return std::make_unique<QGuiApplication>(argc, argv);
}

} // namespace fieldlab::cli
