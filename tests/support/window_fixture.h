#pragma once
// The window as the UI suites set it up before each test: made, sized if asked, given a recovery
// file of its own if asked (never the user's), shown, and exposed before the test goes on.

#include "widgets/main_window.h"

#include <QSize>
#include <QString>
#include <QTest>

#include <memory>

namespace fieldlab::testing {

struct WindowSetup {
    QSize size;           ///< invalid: the window's own (1400 × 900)
    QString recoveryFile; ///< "": the default path (the suites set FIELDLAB_RECOVERY_FILE or a file)
};

/// Makes window anew as setup says and shows it; true once it is exposed (QVERIFY it).
inline bool showWindow(std::unique_ptr<MainWindow> &window, const WindowSetup &setup = {})
{
    window = std::make_unique<MainWindow>();
    if (setup.size.isValid())
        window->resize(setup.size);
    if (!setup.recoveryFile.isEmpty())
        window->setRecoveryFile(setup.recoveryFile);
    window->show();
    return QTest::qWaitForWindowExposed(window.get());
}

} // namespace fieldlab::testing
