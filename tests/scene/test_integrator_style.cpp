// One colour per method (integrator_style.h): the same in every lesson, an explicit colour wins,
// and later rows of one colour are told apart by their variant (dashes).

#include "fieldlab/integrator_style.h"
#include "fieldlab/methods.h"
#include "fieldlab/scene_file.h"

#include <QSet>
#include <QTest>

#include <string>
#include <vector>

namespace fieldlab {

namespace {

IntegratorDef row(const std::string &method, const std::string &color = {})
{
    IntegratorDef def;
    def.solver.method = method;
    def.color = color;
    return def;
}

bool isHexColour(const std::string &c)
{
    return c.size() == 7 && c[0] == '#' && c.find_first_not_of("0123456789abcdef", 1) == std::string::npos;
}

} // namespace

class TestIntegratorStyle : public QObject {
    Q_OBJECT

private slots:
    /// Every method of the catalogue has its own colour: a method added without one fails here.
    void everyMethodItsOwnColour()
    {
        QSet<QString> seen;
        for (const MethodInfo &m : methodCatalog()) {
            const std::string c = methodColor(m.name);
            QVERIFY2(isHexColour(c), m.name.c_str());
            QVERIFY2(!seen.contains(QString::fromStdString(c)),
                     qPrintable(QStringLiteral("%1 shares the colour %2").arg(QString::fromStdString(m.name), QString::fromStdString(c))));
            seen.insert(QString::fromStdString(c));
        }
        QVERIFY(seen.size() >= 11);
        // The two the lessons name: Euler vermillion, RK4 blue (Okabe–Ito).
        QCOMPARE(methodColor("euler"), std::string("#d55e00"));
        QCOMPARE(methodColor("rk4"), std::string("#0072b2"));
        // A name the table does not know still gets a valid colour, the same each time.
        QVERIFY(isHexColour(methodColor("no-such-method")));
        QCOMPARE(methodColor("no-such-method"), methodColor("no-such-method"));
    }

    void variants_data()
    {
        QTest::addColumn<QStringList>("methods");  // "method" or "method=#colour"
        QTest::addColumn<QStringList>("expected"); // "colour/variant" per row
        const QString euler = "#d55e00", rk4 = "#0072b2";
        QTest::newRow("distinct methods") << QStringList{"euler", "rk4"} << QStringList{euler + "/0", rk4 + "/0"};
        QTest::newRow("three euler rows, rk4 between")
            << QStringList{"euler", "euler", "rk4", "euler"} << QStringList{euler + "/0", euler + "/1", rk4 + "/0", euler + "/2"};
        QTest::newRow("explicit colour wins") << QStringList{"euler=#123456", "euler"} << QStringList{"#123456/0", euler + "/0"};
        QTest::newRow("explicit equal to a method's colour is a variant")
            << QStringList{"euler=#0072B2", "rk4"} << QStringList{rk4 + "/0", rk4 + "/1"};
        QTest::newRow("one row") << QStringList{"radau5"} << QStringList{QString::fromStdString(methodColor("radau5")) + "/0"};
    }

    void variants()
    {
        QFETCH(QStringList, methods);
        QFETCH(QStringList, expected);
        std::vector<IntegratorDef> rows;
        for (const QString &m : methods) {
            const QStringList parts = m.split('=');
            rows.push_back(row(parts[0].toStdString(), parts.size() > 1 ? parts[1].toStdString() : std::string()));
        }
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const IntegratorStyle style = integratorStyle(rows, i);
            QCOMPARE(QStringLiteral("%1/%2").arg(QString::fromStdString(style.color)).arg(style.variant), expected[int(i)]);
        }
        QCOMPARE(integratorStyle(rows, rows.size()).color, std::string()); // past the end: nothing
    }

    /// A row without a chosen colour is written without one, so it keeps following its method;
    /// a chosen one is written and read back.
    void colourKeyWrittenOnlyWhenChosen()
    {
        Scene scene = defaultScene();
        scene.integrators = {row("euler"), row("rk4", "#abcdef")};
        const std::string text = serializeScene(scene);
        QCOMPARE(text.find("#d55e00"), std::string::npos);
        QVERIFY(text.find("\"#abcdef\"") != std::string::npos);
        const Scene back = parseScene(text);
        QCOMPARE(back.integrators[0].color, std::string());
        QCOMPARE(back.integrators[1].color, std::string("#abcdef"));
        // Changing the method of the first row changes its colour; the second keeps its own.
        Scene changed = back;
        changed.integrators[0].solver.method = "dopri5";
        changed.integrators[1].solver.method = "dopri5";
        QCOMPARE(integratorStyle(changed.integrators, 0).color, methodColor("dopri5"));
        QCOMPARE(integratorStyle(changed.integrators, 1).color, std::string("#abcdef"));
    }
};

} // namespace fieldlab

QTEST_GUILESS_MAIN(fieldlab::TestIntegratorStyle)
#include "test_integrator_style.moc"
