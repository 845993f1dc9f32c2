// fieldlab: the explorer window.

#include "widgets/main_window.h"
#include "widgets/presentation_mode.h"
#include "widgets/translations.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QMessageBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("FieldLab"));
    QApplication::setOrganizationName(QStringLiteral("FieldLab"));
    QApplication::setApplicationVersion(QStringLiteral(FIELDLAB_VERSION));
    // The installed icon and desktop entry's name: docks and taskbars match the window to them.
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/" FIELDLAB_APP_ID ".svg")));
    QGuiApplication::setDesktopFileName(QStringLiteral(FIELDLAB_APP_ID));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Vector fields and ODE integrators for the classroom."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("scene"), QStringLiteral("A scene file to open."), QStringLiteral("[scene]"));
    QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                  QStringLiteral("Save a picture of the window to FILE once the runs are done, then quit."),
                                  QStringLiteral("FILE"));
    parser.addOption(screenshot);
    QCommandLineOption presentation(QStringLiteral("presentation"),
                                    QStringLiteral("Start in presentation mode (View > Presentation Mode, F11): full screen, "
                                                   "the docks hidden, everything drawn larger; with --screenshot, its picture."));
    parser.addOption(presentation);
    QCommandLineOption language(QStringLiteral("lang"),
                                QStringLiteral("The window's language: %1 (default: from the system locale).")
                                    .arg(fieldlab::availableLanguages().join(QStringLiteral(" or "))),
                                QStringLiteral("LANG"));
    parser.addOption(language);
    parser.process(app);

    // Before any widget exists: every tr() is resolved when the window builds itself.
    const QString chosen = parser.isSet(language) ? parser.value(language) : fieldlab::languageForLocale(QLocale::system());
    const fieldlab::InstalledTranslations installed = fieldlab::installTranslations(chosen);
    if (!installed.ok) {
        std::fprintf(stderr, "fieldlab: --lang: %s\n", qUtf8Printable(installed.error));
        return 2;
    }
    // A picture for the README shows the window as anyone first gets it: this user's settings are
    // neither read nor written.
    QTemporaryDir freshSettings;
    if (parser.isSet(screenshot))
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, freshSettings.path());

    fieldlab::MainWindow window;
    // The scene asked for, or the last one; a file that cannot be opened leaves the first lesson
    // on the screen, and says why once the window is up.
    QString error;
    window.startUp(parser.positionalArguments().value(0), &error);
    window.show();
    // Through the window's own action, as F11 does: the screenshot shows what a class sees.
    if (parser.isSet(presentation))
        window.presentation()->setActive(true);
    if (!parser.isSet(screenshot))
        QTimer::singleShot(0, &window, [&window, error] {
            if (!error.isEmpty())
                QMessageBox::warning(&window, QObject::tr("Open Scene"), error);
            window.offerRecovery(); // after a crash
        });
    if (parser.isSet(screenshot)) {
        // For the guide and the README: the window as it looks once every run has arrived.
        const QString file = parser.value(screenshot);
        auto grab = [&window, file] {
            window.grab().save(file);
            QApplication::quit();
        };
        QObject::connect(window.engine(), &fieldlab::ComputeEngine::allFinished, &window,
                         [grab] { QTimer::singleShot(300, grab); });
        QTimer::singleShot(15000, grab);
    }
    return app.exec();
}
