#pragma once
// The gallery's texts (a scene's title, description and the other texts of its lesson) in the
// language of the installed translator. They are translated in the context "Gallery", keyed by the
// English text of the scene file, which stays as it is in the scene and in what is saved:
// resources/translations/gallery_strings.h lists them for lupdate (scripts/update-translations.sh
// regenerates it from resources/scenes). A text of the user's own scene has no translation and is
// shown as written; without a translator (fieldlab-cli) every text is the English original.

#include <QCoreApplication>
#include <QString>

#include <string>

namespace fieldlab {

/// A scene's text as the screen and the exports may show it: control characters (C0 but '\n' and
/// '\t', DEL, C1) as escapes ("\x1b", "\x00", "\u009b"), as the CLI prints them (terminal_text.h).
/// SVG and PDF forbid or mangle them, and a NUL would cut the text short.
inline QString displayText(const std::string &text)
{
    const QString raw = QString::fromUtf8(text.data(), qsizetype(text.size()));
    QString shown;
    shown.reserve(raw.size());
    for (const QChar c : raw) {
        const char16_t u = c.unicode();
        if ((u < 0x20 && u != '\n' && u != '\t') || u == 0x7f)
            shown += QStringLiteral("\\x%1").arg(unsigned(u), 2, 16, QLatin1Char('0'));
        else if (u >= 0x80 && u <= 0x9f)
            shown += QStringLiteral("\\u%1").arg(unsigned(u), 4, 16, QLatin1Char('0'));
        else
            shown += c;
    }
    return shown;
}

/// The translation of one of a scene's texts, or the text itself (displayText).
inline QString galleryText(const std::string &english)
{
    if (english.empty())
        return {};
    const QString shown = displayText(english);
    if (shown.size() != QString::fromUtf8(english.data(), qsizetype(english.size())).size())
        return shown; // it held control characters: no gallery text does
    return QCoreApplication::translate("Gallery", english.c_str());
}

} // namespace fieldlab
