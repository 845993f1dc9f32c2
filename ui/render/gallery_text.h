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

/// The translation of one of a scene's texts, or the text itself.
inline QString galleryText(const std::string &english)
{
    if (english.empty())
        return {};
    return QCoreApplication::translate("Gallery", english.c_str());
}

} // namespace fieldlab
