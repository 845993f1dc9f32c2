#pragma once
// The window's language: English (the source strings) or French, chosen from the system locale
// or by `fieldlab --lang fr|en`. FieldLab's own catalogue is compiled in (":/i18n/fieldlab_<lang>.qm",
// the English one holding only plural forms); Qt's own for its standard dialogs and buttons
// (qtbase_fr.qm of Debian's qt6-translations-l10n) is loaded from Qt's translations folder when it
// is installed, and simply missed when it is not.

#include <QLocale>
#include <QString>
#include <QStringList>

namespace fieldlab {

/// The languages FieldLab speaks, as --lang takes them: "en", "fr".
QStringList availableLanguages();

/// The language for a locale: "fr" for any French locale, "en" for every other one.
QString languageForLocale(const QLocale &locale);

/// What installing a language loaded.
struct InstalledTranslations {
    bool ok = false;     ///< FieldLab's catalogue for the language was found and installed
    bool qtBase = false; ///< Qt's own catalogue (standard dialogs, buttons) was found and installed
    QString error;       ///< why not ok: "unknown language 'de' (accepted: en, fr)"
};

/// Installs the translators of a language (one of availableLanguages()) on the application,
/// replacing those installed by an earlier call. Call before building any window.
InstalledTranslations installTranslations(const QString &language);

/// The language the last successful installTranslations put in place: "en" before any.
QString installedLanguage();

} // namespace fieldlab
