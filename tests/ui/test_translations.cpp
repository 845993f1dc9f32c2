// The French translation is complete and the window speaks it: lupdate run over the sources into a
// temporary catalogue finds no message that the committed fieldlab_fr.ts lacks or leaves
// unfinished, and the committed catalogue holds nothing else (no unfinished, obsolete or vanished
// entry); the English catalogue has every plural form; the translations keep the source's
// placeholders and accelerators; the committed list of the gallery's texts is the one the scene
// files give; the compiled catalogues load; with French installed the menus, the gallery and the
// scene panel are French while the saved scene keeps its English texts; `fieldlab --lang` refuses
// an unknown language by name.

#include "ui_support.h"

#include "widgets/number_edit.h"
#include "widgets/scene_panel.h"
#include "widgets/translations.h"

#include "gallery_strings.h"
#include "preset_strings.h"

#include "fieldlab/presets.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLibraryInfo>
#include <QListWidget>
#include <QMenuBar>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <map>
#include <memory>
#include <set>

namespace fieldlab {

using namespace testing;

namespace {

const QString kSourceDir = QStringLiteral(FIELDLAB_SOURCE_DIR);
const QString kTranslationsDir = kSourceDir + QStringLiteral("/resources/translations");

/// The lessons of the gallery: one scene file each in resources/scenes.
int galleryFileCount()
{
    return int(QDir(kSourceDir + QStringLiteral("/resources/scenes")).entryList({QStringLiteral("*.json")}, QDir::Files).size());
}

/// One message of a .ts file, as lupdate identifies it.
struct MessageKey {
    QString context, source, comment;
    bool operator<(const MessageKey &o) const
    {
        return std::tie(context, source, comment) < std::tie(o.context, o.source, o.comment);
    }
};

struct Message {
    QString type;               ///< the translation's type attribute: "" when finished
    QStringList translations;   ///< one, or one per plural form
    bool numerus = false;
};

using Catalogue = std::map<MessageKey, Message>;

Catalogue readTs(const QString &path, QString *error)
{
    Catalogue catalogue;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        *error = path + QStringLiteral(": ") + file.errorString();
        return catalogue;
    }
    QXmlStreamReader xml(&file);
    QString context;
    MessageKey key;
    Message message;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement()) {
            if (xml.isEndElement() && xml.name() == QLatin1String("message"))
                catalogue[key] = message;
            continue;
        }
        const auto name = xml.name();
        if (name == QLatin1String("name")) {
            context = xml.readElementText();
        } else if (name == QLatin1String("message")) {
            key = {context, {}, {}};
            message = {};
            message.numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
        } else if (name == QLatin1String("source")) {
            key.source = xml.readElementText();
        } else if (name == QLatin1String("comment")) {
            key.comment = xml.readElementText();
        } else if (name == QLatin1String("translation")) {
            message.type = xml.attributes().value(QLatin1String("type")).toString();
            if (!message.numerus)
                message.translations << xml.readElementText();
        } else if (name == QLatin1String("numerusform")) {
            message.translations << xml.readElementText();
        }
    }
    if (xml.hasError())
        *error = path + QStringLiteral(": ") + xml.errorString();
    return catalogue;
}

QString describe(const MessageKey &key) { return QStringLiteral("[%1] \"%2\"").arg(key.context, key.source); }

/// Runs a program to its end; its standard error in *errors.
int run(const QString &program, const QStringList &arguments, QString *errors = nullptr)
{
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen")); // fieldlab needs no display
    process.setProcessEnvironment(environment);
    process.start(program, arguments);
    if (!process.waitForFinished(120000))
        return -1;
    if (errors != nullptr)
        *errors = QString::fromUtf8(process.readAllStandardError());
    return process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
}

/// The %1…%99 and %n placeholders of a text, each once.
std::set<QString> placeholders(const QString &text)
{
    std::set<QString> found;
    static const QRegularExpression pattern(QStringLiteral("%(\\d+|n)"));
    for (auto it = pattern.globalMatch(text); it.hasNext();)
        found.insert(it.next().captured(0));
    return found;
}

/// How many accelerator markers (a single '&', not "&&") a text has.
int accelerators(const QString &text)
{
    int n = 0;
    for (int i = 0; i < text.size(); ++i)
        if (text[i] == QLatin1Char('&')) {
            if (i + 1 < text.size() && text[i + 1] == QLatin1Char('&'))
                ++i;
            else
                ++n;
        }
    return n;
}

} // namespace

class TestTranslations : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        qputenv("FIELDLAB_RECOVERY_FILE", m_dir.filePath(QStringLiteral("recovery.json")).toUtf8());
    }

    void cleanup() { installTranslations(QStringLiteral("en")); }

    void everyMessageTranslated_data()
    {
        QTest::addColumn<QString>("ts");
        QTest::addColumn<QStringList>("options"); // lupdate's, as scripts/update-translations.sh gives them
        QTest::addColumn<int>("pluralForms");     // French: one for 0 and 1, one above
        QTest::newRow("fr") << QStringLiteral("fieldlab_fr.ts") << QStringList{QStringLiteral("-target-language"), QStringLiteral("fr_FR")} << 2;
        QTest::newRow("en plurals") << QStringLiteral("fieldlab_en.ts")
                                    << QStringList{QStringLiteral("-pluralonly"), QStringLiteral("-target-language"), QStringLiteral("en")} << 2;
    }

    void everyMessageTranslated()
    {
        QFETCH(QString, ts);
        QFETCH(QStringList, options);
        QFETCH(int, pluralForms);
        const QString fresh = m_dir.filePath(QStringLiteral("fresh_") + ts);
        QString errors;
        const QStringList arguments = QStringList{QStringLiteral("-silent"), QStringLiteral("-locations"), QStringLiteral("none"),
                                                  QStringLiteral("-source-language"), QStringLiteral("en")}
                                      + options
                                      + QStringList{kSourceDir + QStringLiteral("/ui"), kSourceDir + QStringLiteral("/app"),
                                                    kTranslationsDir, QStringLiteral("-ts"), fresh};
        QCOMPARE(run(QStringLiteral(FIELDLAB_LUPDATE), arguments, &errors), 0);
        QString error;
        const Catalogue found = readTs(fresh, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const Catalogue committed = readTs(kTranslationsDir + QLatin1Char('/') + ts, &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QVERIFY(!found.empty());

        QStringList problems;
        for (const auto &[key, message] : found) {
            const auto it = committed.find(key);
            if (it == committed.end()) {
                problems << QStringLiteral("missing: ") + describe(key);
                continue;
            }
            const Message &m = it->second;
            const int forms = message.numerus ? pluralForms : 1;
            bool empty = m.translations.size() != forms;
            for (const QString &t : m.translations)
                empty = empty || t.isEmpty();
            if (!m.type.isEmpty() || empty)
                problems << QStringLiteral("unfinished: ") + describe(key);
        }
        for (const auto &[key, message] : committed) {
            if (found.count(key) == 0)
                problems << QStringLiteral("no longer in the sources: ") + describe(key);
            if (!message.type.isEmpty())
                problems << QStringLiteral("type=\"%1\": ").arg(message.type) + describe(key);
        }
        QVERIFY2(problems.isEmpty(), qPrintable(QStringLiteral("%1 (run scripts/update-translations.sh and translate):\n  %2")
                                                    .arg(ts, problems.join(QStringLiteral("\n  ")))));
        QCOMPARE(committed.size(), found.size());
    }

    void placeholdersAndAcceleratorsKept()
    {
        QString error;
        const Catalogue committed = readTs(kTranslationsDir + QStringLiteral("/fieldlab_fr.ts"), &error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QStringList problems;
        for (const auto &[key, message] : committed)
            for (const QString &t : message.translations) {
                if (placeholders(t) != placeholders(key.source))
                    problems << QStringLiteral("placeholders: %1 → \"%2\"").arg(describe(key), t);
                if (accelerators(t) != accelerators(key.source))
                    problems << QStringLiteral("accelerators: %1 → \"%2\"").arg(describe(key), t);
            }
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
    }

    void galleryListMatchesScenes()
    {
        const QString generated = m_dir.filePath(QStringLiteral("gallery_strings.h"));
        QCOMPARE(run(QStringLiteral(FIELDLAB_CMAKE),
                     {QStringLiteral("-DSCENES_DIR=") + kSourceDir + QStringLiteral("/resources/scenes"),
                      QStringLiteral("-DOUTPUT=") + generated, QStringLiteral("-P"),
                      kSourceDir + QStringLiteral("/scripts/gallery_strings.cmake")}),
                 0);
        QFile fresh(generated), committed(kTranslationsDir + QStringLiteral("/gallery_strings.h"));
        QVERIFY(fresh.open(QIODevice::ReadOnly));
        QVERIFY(committed.open(QIODevice::ReadOnly));
        QVERIFY2(fresh.readAll() == committed.readAll(),
                 "resources/translations/gallery_strings.h differs from the scene files: run scripts/update-translations.sh");
        // Each scene with a title, a description, what to do and what to look for, and Arenstorf's
        // two marks (the Earth and the Moon) in lessons 10 and 25.
        QCOMPARE(int(std::size(kGalleryStrings)), 4 * galleryFileCount() + 2 * 2);
    }

    void presetListMatchesCatalogue()
    {
        std::set<std::string> catalogue, listed;
        for (const PresetInfo &p : presetCatalog())
            catalogue.insert(p.description);
        for (const char *text : kPresetStrings)
            listed.insert(text);
        QVERIFY2(catalogue == listed, "resources/translations/preset_strings.h must list exactly the descriptions of presetCatalog()");
        QCOMPARE(int(listed.size()), 16);
    }

    void cataloguesLoad_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<int>("runs");
        QTest::addColumn<QString>("sentence"); // "%n run(s) reached t = %1" for that many runs
        QTest::newRow("fr, 1 run") << QStringLiteral("fr") << 1 << QStringLiteral("1 calcul a atteint t = %1");
        QTest::newRow("fr, 0 runs") << QStringLiteral("fr") << 0 << QStringLiteral("0 calcul a atteint t = %1");
        QTest::newRow("fr, 4 runs") << QStringLiteral("fr") << 4 << QStringLiteral("4 calculs ont atteint t = %1");
        QTest::newRow("en, 1 run") << QStringLiteral("en") << 1 << QStringLiteral("1 run reached t = %1");
        QTest::newRow("en, 4 runs") << QStringLiteral("en") << 4 << QStringLiteral("4 runs reached t = %1");
    }

    void cataloguesLoad()
    {
        QFETCH(QString, language);
        QFETCH(int, runs);
        QFETCH(QString, sentence);
        const InstalledTranslations installed = installTranslations(language);
        QVERIFY2(installed.ok, qPrintable(installed.error));
        QCOMPARE(QCoreApplication::translate("fieldlab::MainWindow", "%n run(s) reached t = %1", nullptr, runs), sentence);
        // Qt's own French, where Debian's qt6-translations-l10n is installed (scripts/deps.sh).
        const bool qtBaseInstalled =
            QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_fr.qm"));
        QCOMPARE(installed.qtBase, language == QLatin1String("fr") && qtBaseInstalled);
        if (installed.qtBase)
            QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Annuler"));
    }

    void unknownLanguageRefused_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("de") << QStringLiteral("de");
        QTest::newRow("FR") << QStringLiteral("FR");
        QTest::newRow("empty") << QString();
    }

    void unknownLanguageRefused()
    {
        QFETCH(QString, language);
        const QString expected = QStringLiteral("unknown language '%1' (accepted: en, fr)").arg(language);
        const InstalledTranslations installed = installTranslations(language);
        QVERIFY(!installed.ok);
        QCOMPARE(installed.error, expected);
        QString errors;
        QCOMPARE(run(QStringLiteral(FIELDLAB_APP), {QStringLiteral("--lang"), language}, &errors), 2);
        // Its own line among whatever Qt says on standard error.
        QCOMPARE(errors.split(QLatin1Char('\n')).filter(QStringLiteral("fieldlab:")),
                 QStringList{QStringLiteral("fieldlab: --lang: %1").arg(expected)});
    }

    // A number box reads the decimal comma while the window speaks French, and only then: in
    // English a comma is refused, as a decimal comma ("2,5") and as a thousands separator ("1,000",
    // neither one nor a thousand); in French "1,000" is one.
    void numbersInTheWindowsLanguage_data()
    {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QString>("typed");
        QTest::addColumn<bool>("accepted");
        QTest::addColumn<double>("value");
        QTest::newRow("en point") << QStringLiteral("en") << QStringLiteral("2.5") << true << 2.5;
        QTest::newRow("en comma") << QStringLiteral("en") << QStringLiteral("2,5") << false << 0.0;
        QTest::newRow("en grouping") << QStringLiteral("en") << QStringLiteral("1,000") << false << 0.0;
        QTest::newRow("fr comma") << QStringLiteral("fr") << QStringLiteral("2,5") << true << 2.5;
        QTest::newRow("fr comma exponent") << QStringLiteral("fr") << QStringLiteral("1,5e-3") << true << 1.5e-3;
        QTest::newRow("fr negative, blanks") << QStringLiteral("fr") << QStringLiteral(" -0,125 ") << true << -0.125;
        QTest::newRow("fr three decimals") << QStringLiteral("fr") << QStringLiteral("1,000") << true << 1.0;
        QTest::newRow("fr point") << QStringLiteral("fr") << QStringLiteral("2.5") << true << 2.5;
        QTest::newRow("fr comma and point") << QStringLiteral("fr") << QStringLiteral("1,000.5") << false << 0.0;
        QTest::newRow("fr two commas") << QStringLiteral("fr") << QStringLiteral("1,2,3") << false << 0.0;
        QTest::newRow("fr comma alone") << QStringLiteral("fr") << QStringLiteral(",") << false << 0.0;
    }

    void numbersInTheWindowsLanguage()
    {
        QFETCH(QString, language);
        QFETCH(QString, typed);
        QFETCH(bool, accepted);
        QFETCH(double, value);
        QVERIFY(installTranslations(language).ok);
        double parsed = -7;
        QCOMPARE(NumberEdit::parse(typed, parsed), accepted);
        if (accepted)
            QCOMPARE(parsed, value);
        // The box takes it as typed and shows it in the one notation of the files, or refuses it
        // and shows the value in use again.
        NumberEdit box;
        box.setValue(-7);
        QSignalSpy edited(&box, &NumberEdit::valueEdited);
        QSignalSpy refused(&box, &NumberEdit::entryRefused);
        box.setText(typed);
        emit box.editingFinished();
        QCOMPARE(edited.count(), accepted ? 1 : 0);
        QCOMPARE(refused.count(), accepted ? 0 : 1);
        QCOMPARE(box.value(), accepted ? value : -7.0);
        QCOMPARE(box.text(), NumberEdit::format(box.value()));
    }

    void windowInFrench()
    {
        QVERIFY(installTranslations(QStringLiteral("fr")).ok);
        MainWindow window;
        QStringList menus;
        for (QAction *a : window.menuBar()->actions())
            menus << a->text();
        QCOMPARE(menus.value(0), QStringLiteral("&Fichier"));
        QVERIFY2(menus.contains(QStringLiteral("&Affichage")), qPrintable(menus.join(QLatin1Char(','))));
        QCOMPARE(window.windowTitle(), QStringLiteral("Euler part en spirale vers l’extérieur[*] — FieldLab"));

        // The gallery lists the translated titles, in the order of the files.
        QListWidget *gallery = window.scenePanel()->gallery();
        QCOMPARE(gallery->count(), galleryFileCount());
        QCOMPARE(gallery->item(0)->text(), QStringLiteral("Euler part en spirale vers l’extérieur"));
        QCOMPARE(gallery->item(13)->text(), QStringLiteral("Col")); // 12-saddle.json
        bool described = false;
        for (QLabel *label : window.scenePanel()->findChildren<QLabel *>())
            described = described || label->text().startsWith(QStringLiteral("Les trajectoires du champ de rotation sont des cercles."));
        QVERIFY(described);

        // The View menu's checks follow the scene whatever the language (object names, not texts).
        auto *arrows = window.menuBar()->findChild<QAction *>(QStringLiteral("show-Arrows"));
        QVERIFY(arrows != nullptr);
        QCOMPARE(arrows->text(), QStringLiteral("Flèches"));
        QVERIFY(arrows->isChecked());

        // The scene keeps its English texts, in memory and saved.
        QCOMPARE(QString::fromStdString(window.scene().title), QStringLiteral("Euler spirals out"));
        const QString saved = m_dir.filePath(QStringLiteral("saved.json"));
        QString error;
        QVERIFY2(window.saveScene(saved, &error), qPrintable(error));
        const Scene reread = loadSceneFile(saved.toStdString());
        QCOMPARE(QString::fromStdString(reread.title), QStringLiteral("Euler spirals out"));
        QVERIFY(QString::fromStdString(reread.description).startsWith(QStringLiteral("The rotation field's trajectories")));
    }

private:
    QTemporaryDir m_dir;
};

} // namespace fieldlab

QTEST_MAIN(fieldlab::TestTranslations)
#include "test_translations.moc"
