// The stability function of every method, against the steppers themselves and against theory:
// on x' = λx a step multiplies the state by R(hλ) (METHODS.md §2, §5). Euler's region is the
// disc |z + 1| ≤ 1, so hλ = −2.5 is outside it and inside implicit Euler's; the trapezoid rule is
// neutral on the imaginary axis; the real-axis limits are 2 for Euler and ≈ 2.785 for RK4.

#include "fieldlab/evaluator.h"
#include "fieldlab/methods.h"
#include "fieldlab/presets.h"
#include "fieldlab/expression_system.h"
#include "fieldlab/stability_function.h"

#include "method_theory.h"

#include <QTest>

#include <cmath>
#include <limits>

namespace fieldlab {

namespace {

/// One step of h = 1 of the method itself on the real form of x' = λx: (u, v)' = (a u − b v,
/// b u + a v) for λ = a + ib, from (1, 0); the result is (Re R(λ), Im R(λ)).
Complex measuredAmplification(const std::string &method, Complex lambda)
{
    ExpressionDef def;
    def.variables = {"u", "v"};
    def.rhs = {"a*u - b*v", "b*u + a*v"};
    def.parameters = {{"a", lambda.real()}, {"b", lambda.imag()}};
    const ExpressionSystem system(def);
    RunStats stats;
    Evaluator f(system, stats);
    auto stepper = makeStepper(method);
    stepper->reset(2);
    Vector x(2), x1(2);
    x << 1, 0;
    stepper->step(f, 0, x, 1.0, x1, nullptr);
    return {x1[0], x1[1]};
}

/// The (2, 3) Padé approximant of eᶻ: Radau IIA's R, written independently of its tableau.
Complex radauPade(Complex z)
{
    return (1.0 + 2.0 * z / 5.0 + z * z / 20.0) / (1.0 - 3.0 * z / 5.0 + 3.0 * z * z / 20.0 - z * z * z / 60.0);
}

} // namespace

/// A one-step method of x' = f(X): it has R(z) (not verlet's x'' = a(x), not a multistep method).
bool oneStep(const MethodInfo &info) { return !info.secondOrder && info.multistepSteps == 0 && info.minOrder == 0; }

class TestStabilityFunction : public QObject {
    Q_OBJECT

    /// The stability check's growth (StepGrowth: P/Q for an explicit or diagonally implicit method,
    /// the substitution for a fully implicit one) is |R| of the closed form, and the same bits at z̄.
    static void checkGrowth(const std::string &method, Complex z, Complex closed, double tolerance)
    {
        const StepGrowth growth(method);
        const double g = growth(z);
        QVERIFY2(std::abs(g - std::abs(closed)) <= tolerance * std::max(1.0, std::abs(closed)),
                 qPrintable(QString("growth at %1%2i: %3 against %4").arg(z.real()).arg(z.imag(), 0, 'g', 6, QChar('+'))
                                .arg(g, 0, 'g', 17).arg(std::abs(closed), 0, 'g', 17)));
        QVERIFY(growth.conjugateSymmetric());
        QVERIFY(growth(std::conj(z)) == g);
    }

private slots:
    void matchesTheStepper_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("re");
        QTest::addColumn<double>("im");
        // Every method with a fixed-step mode: one step of it is the amplification R(z).
        for (const std::string &m : testing::catalogMethods([](const MethodInfo &i) { return !i.adaptiveOnly && oneStep(i); }))
            for (Complex z : {Complex(-2.5, 0), Complex(-0.3, 1.7), Complex(0.4, -0.9), Complex(-7, 3)})
                QTest::addRow("%s at %g%+gi", m.c_str(), z.real(), z.imag()) << QString::fromStdString(m) << z.real()
                                                                             << z.imag();
    }

    void matchesTheStepper()
    {
        QFETCH(QString, method);
        QFETCH(double, re);
        QFETCH(double, im);
        const Complex z(re, im);
        const Complex formula = stabilityFunction(method.toStdString(), z);
        const Complex measured = measuredAmplification(method.toStdString(), z);
        QVERIFY2(std::abs(formula - measured) <= 1e-10 * std::max(1.0, std::abs(measured)),
                 qPrintable(QString("R = %1%2i, the stepper gives %3%4i")
                                .arg(formula.real()).arg(formula.imag(), 0, 'g', 12, QChar('+'))
                                .arg(measured.real()).arg(measured.imag())));
    }

    void everyMethodHasItsTheory()
    {
        // The rows of method_theory.h are the catalogue's, with the same order (a new method of
        // the registry needs its row there).
        QStringList catalogue, theory;
        for (const std::string &m : testing::catalogMethods())
            catalogue << QString::fromStdString(m);
        for (const testing::MethodTheory &t : testing::methodTheories())
            theory << QString::fromLatin1(t.name);
        QCOMPARE(catalogue, theory);
        for (const MethodInfo &info : methodCatalog()) {
            const testing::MethodTheory *t = testing::methodTheory(info.name);
            QCOMPARE(info.order, t->order);
            QCOMPARE(info.adaptiveOnly, !t->fixedMode);
            QCOMPARE(info.errorOrder > 0, t->embedded);
        }
    }

    void stabilityFunctionIsTheClosedForm_data()
    {
        QTest::addColumn<QString>("method");
        for (const std::string &m : testing::catalogMethods(oneStep))
            QTest::newRow(m.c_str()) << QString::fromStdString(m);
    }

    void stabilityFunctionIsTheClosedForm()
    {
        // R from the registry's tableau, 1 + z bᵀ(I − zA)⁻¹1, is the closed form theory gives.
        QFETCH(QString, method);
        const testing::MethodTheory *theory = testing::methodTheory(method.toStdString());
        QVERIFY2(theory != nullptr, "no row in method_theory.h");
        for (Complex z : {Complex(-2.5, 0), Complex(-0.3, 1.7), Complex(0.4, -0.9), Complex(-7, 3), Complex(0, 5),
                          Complex(-20, 10)}) {
            const Complex tableau = stabilityFunction(method.toStdString(), z), closed = theory->stability(z);
            QVERIFY2(std::abs(tableau - closed) <= 1e-12 * std::max(1.0, std::abs(closed)),
                     qPrintable(QString("at %1%2i: %3 against %4").arg(z.real()).arg(z.imag(), 0, 'g', 6, QChar('+'))
                                    .arg(std::abs(tableau), 0, 'g', 17).arg(std::abs(closed), 0, 'g', 17)));
            checkGrowth(method.toStdString(), z, closed, 1e-12);
        }
    }

    void stabilityFunctionFarFromTheOrigin_data() { stabilityFunctionIsTheClosedForm_data(); }

    void stabilityFunctionFarFromTheOrigin()
    {
        // Far out in the plane, where the stability view's wide windows reach: an explicit method's
        // I − zA has determinant 1 but entries of size |z|, and R is still its polynomial (no pole);
        // an implicit method's R tends to its limit at infinity.
        QFETCH(QString, method);
        const testing::MethodTheory *theory = testing::methodTheory(method.toStdString());
        QVERIFY2(theory != nullptr, "no row in method_theory.h");
        for (Complex z : {Complex(-1e3, 0), Complex(-4e3, 3e3), Complex(0, 1e3), Complex(-1e4, 0), Complex(250, -700)}) {
            const Complex tableau = stabilityFunction(method.toStdString(), z), closed = theory->stability(z);
            QVERIFY2(std::isfinite(std::abs(tableau)), qPrintable(QString("R(%1%2i) is not finite")
                                                                      .arg(z.real()).arg(z.imag(), 0, 'g', 6, QChar('+'))));
            QVERIFY2(std::abs(tableau - closed) <= 1e-10 * std::max(1.0, std::abs(closed)),
                     qPrintable(QString("at %1%2i: %3 against %4").arg(z.real()).arg(z.imag(), 0, 'g', 6, QChar('+'))
                                    .arg(std::abs(tableau), 0, 'g', 17).arg(std::abs(closed), 0, 'g', 17)));
            checkGrowth(method.toStdString(), z, closed, 1e-10);
        }
    }

    void growthPolynomials_data()
    {
        QTest::addColumn<QString>("method");
        QTest::addColumn<QVector<double>>("numerator");
        QTest::addColumn<QVector<double>>("diagonal");
        // Explicit: γₖ = 1/k! up to the order; dopri5's sixth is 1/600 (its R is not the Taylor
        // polynomial beyond z⁵); bs23's FSAL stage has b₄ = 0, so its R stops at z³.
        QTest::newRow("euler") << "euler" << QVector<double>{1, 1} << QVector<double>{};
        QTest::newRow("midpoint") << "midpoint" << QVector<double>{1, 1, 0.5} << QVector<double>{};
        QTest::newRow("rk4") << "rk4" << QVector<double>{1, 1, 1.0 / 2, 1.0 / 6, 1.0 / 24} << QVector<double>{};
        QTest::newRow("bs23") << "bs23" << QVector<double>{1, 1, 1.0 / 2, 1.0 / 6} << QVector<double>{};
        QTest::newRow("dopri5") << "dopri5" << QVector<double>{1, 1, 1.0 / 2, 1.0 / 6, 1.0 / 24, 1.0 / 120, 1.0 / 600}
                                << QVector<double>{};
        // One implicit stage: 1/(1 − z), (1 + z/2)/(1 − z/2) for both the midpoint and the trapezoid.
        QTest::newRow("implicit-euler") << "implicit-euler" << QVector<double>{1} << QVector<double>{1};
        QTest::newRow("implicit-midpoint") << "implicit-midpoint" << QVector<double>{1, 0.5} << QVector<double>{0.5};
        QTest::newRow("implicit-trapezoid") << "implicit-trapezoid" << QVector<double>{1, 0.5} << QVector<double>{0.5};
        // Fully implicit: the substitution stays.
        QTest::newRow("radau5") << "radau5" << QVector<double>{} << QVector<double>{};
    }

    void growthPolynomials()
    {
        // StepGrowth evaluates R = P/Π(1 − z aᵢᵢ), P made from the tableau's substitution.
        QFETCH(QString, method);
        QFETCH(QVector<double>, numerator);
        QFETCH(QVector<double>, diagonal);
        const StepGrowth growth(method.toStdString());
        auto same = [](const std::vector<long double> &made, const QVector<double> &expected) {
            if (made.size() != std::size_t(expected.size()))
                return false;
            for (int k = 0; k < expected.size(); ++k)
                if (std::abs(double(made[std::size_t(k)]) - expected[k]) > 4 * std::numeric_limits<double>::epsilon() * std::abs(expected[k]))
                    return false;
            return true;
        };
        auto text = [](const std::vector<long double> &p) {
            QStringList terms;
            for (long double c : p)
                terms << QString::number(double(c), 'g', 17);
            return terms.join(QStringLiteral(", "));
        };
        QVERIFY2(same(growth.numerator(), numerator), qPrintable("P: " + text(growth.numerator())));
        QVERIFY2(same(growth.implicitDiagonal(), diagonal), qPrintable("aᵢᵢ: " + text(growth.implicitDiagonal())));
    }

    void lStableGrowth_data()
    {
        QTest::addColumn<QString>("method");
        for (const char *m : {"implicit-euler", "rosenbrock23", "rodas4"})
            QTest::newRow(m) << QString(m);
    }

    void lStableGrowth()
    {
        // R(∞) = 0: P has one degree less than Q, and |R(z)| falls like c/|z| however far out;
        // kept noise in P's top coefficient would stop it near 1e-15. And near a pole 1/aᵢᵢ
        // (rodas4's is six-fold) |R| is the closed form's, where Q's coefficients would cancel.
        QFETCH(QString, method);
        const std::string m = method.toStdString();
        const StepGrowth growth(m);
        QCOMPARE(growth.numerator().size(), growth.implicitDiagonal().size());
        const double near = growth(Complex(-1e8, 0)) * 1e8, far = growth(Complex(-1e16, 0)) * 1e16;
        QVERIFY2(std::abs(far / near - 1) < 1e-6, qPrintable(QString("|z R(z)|: %1 at 1e8, %2 at 1e16").arg(near).arg(far)));
        const testing::MethodTheory *theory = testing::methodTheory(m);
        QVERIFY(theory != nullptr && theory->stability != nullptr);
        for (double offset : {1e-3, 1e-6, -1e-6}) {
            const Complex z((1 + offset) / double(growth.implicitDiagonal().front()), 0);
            const double closed = std::abs(theory->stability(z)), g = growth(z);
            QVERIFY2(std::abs(g / closed - 1) < 1e-8, qPrintable(QString("at %1: %2 against %3").arg(z.real(), 0, 'g', 17)
                                                                 .arg(g, 0, 'g', 17).arg(closed, 0, 'g', 17)));
        }
    }

    void radauIsItsPadeApproximant()
    {
        for (Complex z : {Complex(-2.5, 0), Complex(-0.3, 1.7), Complex(0.4, -0.9), Complex(-70, 30), Complex(0, 5)})
            QVERIFY(std::abs(stabilityFunction("radau5", z) - radauPade(z)) <= 1e-13 * std::abs(radauPade(z)) + 1e-15);
        // L-stable: R(−∞) = 0; the trapezoid rule only A-stable: R(−∞) = −1 (it rings, METHODS.md §9).
        QVERIFY(std::abs(stabilityFunction("radau5", Complex(-1e8, 0))) < 1e-7);
        QVERIFY(std::abs(stabilityFunction("implicit-trapezoid", Complex(-1e8, 0)) + 1.0) < 1e-7);
    }

    void minusTwoPointFiveSeparatesEulerFromImplicitEuler()
    {
        const Complex z(-2.5, 0);
        QCOMPARE(stabilityFunction("euler", z).real(), -1.5);
        QVERIFY(!isStable("euler", z));
        QCOMPARE(stabilityFunction("implicit-euler", z).real(), 1.0 / 3.5);
        QVERIFY(isStable("implicit-euler", z));
        QVERIFY(isStable("rk4", z));       // inside its limit 2.785
        QVERIFY(!isStable("midpoint", z)); // past its limit 2
    }

    void trapezoidIsNeutralOnTheImaginaryAxis()
    {
        for (const char *m : {"implicit-trapezoid", "implicit-midpoint"})
            for (double y : {0.01, 0.5, 1.0, 10.0, 1e4}) {
                QVERIFY(std::abs(std::abs(stabilityFunction(m, Complex(0, y))) - 1.0) < 1e-12);
                QVERIFY(isStable(m, Complex(0, y)));
                QVERIFY(!isStable(m, Complex(1e-3, y))); // the right half-plane grows
            }
        // Euler grows there at any step: |1 + iy| = √(1 + y²) (the outward spiral of METHODS.md §2).
        QCOMPARE(std::abs(stabilityFunction("euler", Complex(0, 0.1))), std::sqrt(1.01));
    }

    void realAxisLimits_data()
    {
        // Every method of the catalogue, its limit the root of |R(−x)| = 1 of its closed form
        // (method_theory.h): 2 for Euler and the order-2 methods, ≈ 2.5127 for the cubic Taylor
        // polynomial (rk3, bs23), ≈ 2.785 for RK4, +∞ for the A-stable ones.
        QTest::addColumn<QString>("method");
        QTest::addColumn<double>("limit");
        // The multistep methods' growth is the largest root of their characteristic polynomial; the
        // methods of x'' = a(x) have none (hasStabilityRegion).
        for (const std::string &m : testing::catalogMethods([](const MethodInfo &i) { return !i.secondOrder; })) {
            const testing::MethodTheory *theory = testing::methodTheory(m);
            QVERIFY2(theory != nullptr, qPrintable(QString::fromStdString(m + ": no row in method_theory.h")));
            QTest::newRow(m.c_str()) << QString::fromStdString(m) << theory->realLimit;
        }
    }

    void realAxisLimits()
    {
        QFETCH(QString, method);
        QFETCH(double, limit);
        const double found = realAxisStabilityLimit(method.toStdString());
        if (std::isinf(limit)) {
            QVERIFY2(std::isinf(found), qPrintable(QString::number(found)));
            return;
        }
        const testing::MethodTheory *theory = testing::methodTheory(method.toStdString());
        // ABM4 PECE's theory row is the boundary locus read to 4 digits (test_multistep finds it to 1e-9).
        const double slack = theory->kind == testing::MethodTheory::Kind::Multistep && limit != 0.3 ? 1e-4 : 1e-6;
        QVERIFY2(std::abs(found - limit) < slack, qPrintable(QString("%1 against %2").arg(found, 0, 'g', 12).arg(limit)));
        // The catalogue's stated limit is the same number.
        QVERIFY(std::abs(findMethod(method.toStdString())->realStabilityLimit - found) < 1e-6);
        if (theory->stability == nullptr) {
            // A multistep method: its largest root is on the unit circle there.
            QVERIFY2(std::abs(stepGrowth(method.toStdString(), Complex(-found, 0)) - 1.0) < 1e-9,
                     qPrintable(QString("growth %1").arg(stepGrowth(method.toStdString(), Complex(-found, 0)), 0, 'g', 17)));
            return;
        }
        // And the stated limit is the root of the closed form: |R(−x)| = 1 there, to rounding.
        QVERIFY2(std::abs(std::abs(theory->stability(Complex(-found, 0))) - 1.0) < 1e-12,
                 qPrintable(QString("|R(−%1)| = %2").arg(found, 0, 'g', 17)
                                .arg(std::abs(theory->stability(Complex(-found, 0))), 0, 'g', 17)));
    }

    void eulerOnDecayLimitsOneAndTwoOverK()
    {
        // x1 = R(−hk) x0: monotone (R ≥ 0) for h ≤ 1/k, alternating for 1/k < h ≤ 2/k, divergent past 2/k.
        for (double hk = 0.05; hk < 4; hk += 0.05) {
            const double r = stabilityFunction("euler", Complex(-hk, 0)).real();
            if (hk <= 1.0 + 1e-12)
                QVERIFY2(r >= -1e-12, qPrintable(QString::number(hk)));
            else if (hk <= 2.0 + 1e-12)
                QVERIFY2(r < 0 && r >= -1 - 1e-12, qPrintable(QString::number(hk)));
            else
                QVERIFY2(std::abs(r) > 1, qPrintable(QString::number(hk)));
            // Implicit Euler: x1 = x0 / (1 + hk), monotone and decaying at every h.
            const double ri = stabilityFunction("implicit-euler", Complex(-hk, 0)).real();
            QVERIFY(ri > 0 && ri < 1);
        }
        QCOMPARE(stabilityFunction("euler", Complex(-1, 0)).real(), 0.0);
    }

    void eulerRegionIsTheUnitDiscAboutMinusOne()
    {
        const StabilityRegion region = stabilityRegion("euler");
        QCOMPARE(int(region.boundary.size()), 1);
        const auto &line = region.boundary.front();
        QVERIFY(line.size() > 100);
        QCOMPARE(line.front(), line.back()); // closed
        const double dx = (region.def.re[1] - region.def.re[0]) / (region.def.columns - 1);
        for (Complex z : line) // each crossing is located on |R| itself, not interpolated
            QVERIFY2(std::abs(std::abs(z + 1.0) - 1.0) < 1e-9,
                     qPrintable(QString("%1%2i").arg(z.real()).arg(z.imag(), 0, 'g', 6, QChar('+'))));
        // The stable nodes cover the disc: π within the cells crossed by the circle (2π·Δx).
        int stable = 0;
        for (int j = 0; j < region.def.rows; ++j)
            for (int i = 0; i < region.def.columns; ++i)
                stable += region.stableAt(i, j);
        QVERIFY(std::abs(stable * dx * dx - M_PI) < 2 * M_PI * dx);
    }

    void implicitEulerRegionIsOutsideTheDiscAboutOne()
    {
        const StabilityRegion region = stabilityRegion("implicit-euler");
        QCOMPARE(int(region.boundary.size()), 1);
        const double dx = (region.def.re[1] - region.def.re[0]) / (region.def.columns - 1);
        for (Complex z : region.boundary.front())
            QVERIFY(std::abs(std::abs(z - 1.0) - 1.0) < 1e-9);
        // The pole z = 1 is a grid node: it counts as unstable, not as NaN.
        const int i = int(std::lround((1.0 - region.def.re[0]) / dx)), j = (region.def.rows - 1) / 2;
        QVERIFY(!region.stableAt(i, j));
    }

    void rk4BoundaryHasUnitModulus()
    {
        const StabilityRegion region = stabilityRegion("rk4");
        QVERIFY(!region.boundary.empty());
        double leftmost = 0;
        for (const auto &line : region.boundary)
            for (Complex z : line) {
                QVERIFY(std::abs(std::abs(stabilityFunction("rk4", z)) - 1.0) < 1e-9);
                leftmost = std::min(leftmost, z.real());
            }
        QVERIFY(std::abs(leftmost + 2.785293563405282) < 1e-9); // the real axis is a grid row
    }

    void jacobianEigenvalues()
    {
        // Harmonic oscillator ω = 2 (analytic Jacobian): ±2i.
        const auto harmonic = makePreset("harmonic", {{"omega", 2.0}});
        Vector x(2);
        x << 0.3, -0.1;
        auto values = fieldlab::jacobianEigenvalues(*harmonic, 0, x);
        QCOMPARE(int(values.size()), 2);
        for (Complex v : values)
            QVERIFY(std::abs(v.real()) < 1e-12 && std::abs(std::abs(v.imag()) - 2.0) < 1e-12);
        // A typed field (forward differences): (−3x, −50y) has −3 and −50 to the differences' accuracy.
        ExpressionDef def;
        def.rhs = {"-3*x", "-50*y"};
        const ExpressionSystem typed(def);
        values = fieldlab::jacobianEigenvalues(typed, 0, x);
        QCOMPARE(int(values.size()), 2);
        const double a = std::min(values[0].real(), values[1].real()), b = std::max(values[0].real(), values[1].real());
        QVERIFY(std::abs(a + 50) < 1e-5 && std::abs(b + 3) < 1e-5);
    }
};

} // namespace fieldlab

QTEST_APPLESS_MAIN(fieldlab::TestStabilityFunction)
#include "test_stability_function.moc"
