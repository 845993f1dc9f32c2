#include "widgets/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>

#include <memory>

namespace fieldlab {

namespace {

/// The translators installed by installTranslations, kept for the application's lifetime.
std::unique_ptr<QTranslator> &ownTranslator()
{
    static std::unique_ptr<QTranslator> translator;
    return translator;
}

std::unique_ptr<QTranslator> &qtTranslator()
{
    static std::unique_ptr<QTranslator> translator;
    return translator;
}

/// Where installTranslations keeps the language it put in place (installedLanguage()).
QString &languageSlot()
{
    static QString language = QStringLiteral("en");
    return language;
}

void replace(std::unique_ptr<QTranslator> &slot, std::unique_ptr<QTranslator> next)
{
    if (slot)
        QCoreApplication::removeTranslator(slot.get());
    slot = std::move(next);
    if (slot)
        QCoreApplication::installTranslator(slot.get());
}

} // namespace

QStringList availableLanguages() { return {QStringLiteral("en"), QStringLiteral("fr")}; }

QString languageForLocale(const QLocale &locale)
{
    return locale.language() == QLocale::French ? QStringLiteral("fr") : QStringLiteral("en");
}

InstalledTranslations installTranslations(const QString &language)
{
    InstalledTranslations installed;
    if (!availableLanguages().contains(language)) {
        installed.error = QStringLiteral("unknown language '%1' (accepted: %2)")
                              .arg(language, availableLanguages().join(QStringLiteral(", ")));
        return installed;
    }
    auto own = std::make_unique<QTranslator>();
    if (!own->load(QStringLiteral(":/i18n/fieldlab_%1.qm").arg(language))) {
        installed.error = QStringLiteral("the compiled-in catalogue :/i18n/fieldlab_%1.qm is missing").arg(language);
        return installed;
    }
    replace(ownTranslator(), std::move(own));
    installed.ok = true;
    languageSlot() = language;
    // English needs nothing of Qt's own; French uses Debian's qtbase_fr.qm where it is installed.
    std::unique_ptr<QTranslator> qt;
    if (language != QLatin1String("en")) {
        qt = std::make_unique<QTranslator>();
        if (!qt->load(QStringLiteral("qtbase_%1").arg(language), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            qt.reset();
    }
    installed.qtBase = qt != nullptr;
    replace(qtTranslator(), std::move(qt));
    return installed;
}

QString installedLanguage() { return languageSlot(); }

} // namespace fieldlab
