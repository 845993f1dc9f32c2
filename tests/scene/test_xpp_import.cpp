// XPPAUT's .ode files: each file below is written from XPPAUT's documented syntax and imported; it
// must solve to the states of the scene a teacher would type for it, to 1e-12. A scene written
// back as .ode must import to itself exactly; every refusal names its line.

#include "scene_compare.h"

#include "fieldlab/scene_file.h"
#include "fieldlab/scene_solver.h"
#include "fieldlab/xpp_file.h"

#include <QtTest>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace fieldlab;

namespace {

/// The largest difference between the two scenes' runs, sample by sample, scaled by max(1, |x|).
double runDifference(const Scene &a, const Scene &b, std::size_t *samples)
{
    const OutputDef every{OutputDef::Kind::EveryStep};
    const std::vector<SceneRun> ra = solveScene(a, every), rb = solveScene(b, every);
    if (ra.size() != rb.size() || ra.empty())
        return INFINITY;
    double worst = 0;
    *samples = 0;
    for (std::size_t r = 0; r < ra.size(); ++r) {
        const Trajectory &ta = ra[r].trajectory, &tb = rb[r].trajectory;
        if (ta.times != tb.times || ta.dimension != tb.dimension || ra[r].result.status != RunStatus::Ok)
            return INFINITY;
        for (std::size_t i = 0; i < ta.states.size(); ++i)
            worst = std::max(worst, std::abs(ta.states[i] - tb.states[i]) / std::max(1.0, std::abs(tb.states[i])));
        *samples += ta.size();
    }
    return worst;
}

Scene scene(const char *json) { return parseScene(json); }

/// JSON written with single quotes, which read as double ones (the texts hold none).
QString quoted(const char *text) { return QString(text).replace('\'', '"'); }

} // namespace

class TestXppImport : public QObject {
    Q_OBJECT

private slots:
    void solvesAsTheScene_data()
    {
        QTest::addColumn<QString>("ode");
        QTest::addColumn<QString>("json");
        const QString common = quoted("{'fieldlab': 1, 'title': 't', ");
        QTest::newRow("van der pol")
            << "# Van der Pol\nx'=y\ny'=mu*(1-x^2)*y-x\npar mu=1\ninit x=2, y=0\n@ total=20, dt=.01\ndone\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['y', 'mu*(1-x^2)*y-x'], 'parameters': {'mu': 1}},"
                             " 'seeds': [[2, 0]], 'time': {'t0': 0, 't1': 20, 'frame': 0.01},"
                             " 'integrators': [{'method': 'rk4', 'h': 0.01}]}");
        QTest::newRow("lotka-volterra, dx/dt, several par")
            << "dx/dt = a*x - b*x*y\ndy/dt = -c*y + d*x*y\npar a=1.5, b=1 c=3, d=1\ninit x=10 y=5\n@ total=15 dt=0.005\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['a*x - b*x*y', '-c*y + d*x*y'],"
                " 'parameters': {'a': 1.5, 'b': 1, 'c': 3, 'd': 1}}, 'seeds': [[10, 5]],"
                " 'time': {'t1': 15, 'frame': 0.005}, 'integrators': [{'method': 'rk4', 'h': 0.005}]}");
        QTest::newRow("fitzhugh-nagumo with aux, 5dp")
            << "# FitzHugh-Nagumo\nv'=v-v^3/3-w+I\nw'=eps*(v+a-b*w)\naux energy=v^2+w^2\npar I=0.5,a=0.7,b=0.8,eps=0.08\n"
               "init v=-1,w=1\n@ meth=5dp, tol=1e-9, atol=1e-10, total=50, dt=0.1\n"
            << common + quoted("'field': {'kind': 'expression', 'variables': ['v', 'w'], 'rhs': ['v-v^3/3-w+I', 'eps*(v+a-b*w)'],"
                " 'parameters': {'I': 0.5, 'a': 0.7, 'b': 0.8, 'eps': 0.08}}, 'seeds': [[-1, 1]],"
                " 'time': {'t1': 50, 'frame': 0.1}, 'invariant': 'v^2+w^2',"
                " 'integrators': [{'method': 'dopri5', 'h': 0.1, 'atol': 1e-10, 'rtol': 1e-9}]}");
        QTest::newRow("user function")
            << "f(u,k)=-k*u**3+sin(u)\nx'=f(x,kk)\ny'=f(y+x,2*kk)\npar kk=0.5\ninit x=1,y=-0.5\n@ total=5, dt=0.01\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['-kk*x^3+sin(x)', '-(2*kk)*(y+x)^3+sin(y+x)'],"
                " 'parameters': {'kk': 0.5}}, 'seeds': [[1, -0.5]], 'time': {'t1': 5, 'frame': 0.01},"
                " 'integrators': [{'method': 'rk4', 'h': 0.01}]}");
        QTest::newRow("an @ block")
            << "x'=-y+x*(1-x^2-y^2)\ny'=x+y*(1-x^2-y^2)\ninit x=0.1,y=0\n"
               "@ t0=1, total=8, dt=0.02, nout=5, xlo=-1.5, xhi=1.5, ylo=-1.2, yhi=1.2, xp=y, yp=x\n"
               "@ meth=qualrk, tol=1e-7, atol=1e-8, maxstor=50000, dtmin=1e-9, dtmax=0.1\ndone\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['-y+x*(1-x^2-y^2)', 'x+y*(1-x^2-y^2)']},"
                " 'view': {'x': [-1.5, 1.5], 'y': [-1.2, 1.2], 'axes': [1, 0]}, 'seeds': [[0.1, 0]],"
                " 'time': {'t0': 1, 't1': 9, 'frame': 0.1},"
                " 'integrators': [{'method': 'rk4', 'h': 0.02, 'adaptive': true, 'atol': 1e-8, 'rtol': 1e-7,"
                " 'max_steps': 50000, 'hmin': 1e-9, 'hmax': 0.1}]}");
        QTest::newRow("derived parameters")
            << "!w2=w^2\n!damp=2*zeta*w\nx'=v\nv'=-w2*x-damp*v\npar w=3, zeta=0.1\nx(0)=1\nv(0)=0\n@ total=10, dt=0.01\n"
            << common + quoted("'field': {'kind': 'expression', 'variables': ['x', 'v'], 'rhs': ['v', '-(w^2)*x-(2*zeta*w)*v'],"
                " 'parameters': {'w': 3, 'zeta': 0.1}}, 'seeds': [[1, 0]], 'time': {'t1': 10, 'frame': 0.01},"
                " 'integrators': [{'method': 'rk4', 'h': 0.01}]}");
        QTest::newRow("continuation")
            << "x'=y\ny'=-sin(x) \\\n   -0.2*y \\\n   +0.5*cos(t)\npar \\\n  unused=1\ninit x=1, \\\n y=0\n@ total=12,\\\n dt=0.01\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['y', '-sin(x)-0.2*y+0.5*cos(t)'],"
                " 'parameters': {'unused': 1}}, 'seeds': [[1, 0]], 'time': {'t1': 12, 'frame': 0.01},"
                " 'integrators': [{'method': 'rk4', 'h': 0.01}]}");
        QTest::newRow("number, case and comments")
            << "# a comment\n\" a note XPPAUT shows\nNUMBER g=9.81, L=2  # gravity, length\nTheta'=Omega # the angle\nomega'=-G/l*SIN(theta)\n"
               "INIT theta=1.2\n@ TOTAL=6 DT=0.005 METH=euler\nDONE\nthis line is after done\n"
            << common + quoted("'field': {'kind': 'expression', 'variables': ['Theta', 'omega'],"
                " 'rhs': ['omega', '-g/L*sin(Theta)'], 'parameters': {'g': 9.81, 'L': 2}}, 'seeds': [[1.2, 0]],"
                " 'time': {'t1': 6, 'frame': 0.005}, 'integrators': [{'method': 'euler', 'h': 0.005}]}");
        QTest::newRow("lorenz, 3-D, backeul")
            << "x'=s*(y-x)\ny'=x*(r-z)-y\nz'=x*y-b*z\npar s=10, r=28, b=2.6666666666666665\ninit x=1,y=1,z=1\n"
               "@ meth=backeul, total=2, dt=0.001, xp=x, yp=z\n"
            << common + quoted("'field': {'kind': 'expression', 'variables': ['x', 'y', 'z'],"
                " 'rhs': ['s*(y-x)', 'x*(r-z)-y', 'x*y-b*z'], 'parameters': {'s': 10, 'r': 28, 'b': 2.6666666666666665}},"
                " 'view': {'axes': [0, 2]}, 'seeds': [[1, 1, 1]], 'time': {'t1': 2, 'frame': 0.001},"
                " 'integrators': [{'method': 'implicit-euler', 'h': 0.001}]}");
        QTest::newRow("logistic, 1-D, backward in time")
            << "n'=r*n*(1-n/k)\npar r=0.8, k=10\ninit n=5\n@ total=4, dt=-0.01, meth=modeuler\n"
            << common + quoted("'field': {'kind': 'expression', 'variables': ['n'], 'rhs': ['r*n*(1-n/k)'],"
                " 'parameters': {'r': 0.8, 'k': 10}}, 'view': {'axes': [0, 0]}, 'seeds': [[5]],"
                " 'time': {'t1': -4, 'frame': 0.01}, 'integrators': [{'method': 'trapezoid', 'h': 0.01}]}");
        QTest::newRow("heav, sign, if, logic, pi")
            << "x'=heav(t-1)*sign(y) + if(x>0 & y<1)then(-x)else(0.5) | 0\ny'=-pi*x\ninit x=0.3, y=0.2\n@ total=3, dt=0.01\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['(t-1<0?0:1)*sign(y) + (x>0 && y<1?-x:0.5) || 0',"
                " '-_pi*x']}, 'seeds': [[0.3, 0.2]], 'time': {'t1': 3, 'frame': 0.01},"
                " 'integrators': [{'method': 'rk4', 'h': 0.01}]}");
        // XPPAUT reads a method by its first letter (load_eqn.c's keys "demragvbqsc582y").
        QTest::newRow("meth by its first letter")
            << "x'=y\ny'=-x-0.1*y\ninit x=1\n@ total=5, dt=0.01, meth=Runge-Kutta\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['y', '-x-0.1*y']}, 'seeds': [[1, 0]],"
                " 'time': {'t1': 5, 'frame': 0.01}, 'integrators': [{'method': 'rk4', 'h': 0.01}]}");
        // XPPAUT reads command words by their first letters too (form_ode.c), and an editor's byte
        // order mark is no part of the first line.
        QTest::newRow("command words by first letters, BOM")
            << "\xEF\xBB\xBFx'=-a*x+b*y\ny'=-c*y\nparameters a=1\nPARS b=2\nnumbers c=3\ninitial x=4, y=1\n"
               "auxiliary e=x^2\nonly x\n@ total=3, dt=0.01\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['-a*x+b*y', '-c*y'],"
                " 'parameters': {'a': 1, 'b': 2, 'c': 3}}, 'seeds': [[4, 1]], 'time': {'t1': 3, 'frame': 0.01},"
                " 'invariant': 'x^2', 'integrators': [{'method': 'rk4', 'h': 0.01}]}");
        QTest::newRow("fixed quantity, adams")
            << "r2=x^2+y^2\nx'=x-y-x*r2\ny'=x+y-y*r2\ninit x=0.01, y=0\n@ total=10, dt=0.01, meth=adams\n"
            << common + quoted("'field': {'kind': 'expression', 'rhs': ['x-y-x*(x^2+y^2)', 'x+y-y*(x^2+y^2)']},"
                " 'seeds': [[0.01, 0]], 'time': {'t1': 10, 'frame': 0.01}, 'integrators': [{'method': 'abm4', 'h': 0.01}]}");
    }

    void solvesAsTheScene()
    {
        QFETCH(QString, ode);
        QFETCH(QString, json);
        const XppImport imported = importXpp(ode.toStdString(), "t");
        const Scene expected = scene(json.toUtf8().constData());
        std::size_t samples = 0;
        const double difference = runDifference(imported.scene, expected, &samples);
        qInfo("%zu samples, largest relative difference %.3g", samples, difference);
        QVERIFY(samples > 100);
        QVERIFY2(difference <= 1e-12, qPrintable(QString::number(difference)));
        // Everything but the formulas' spelling is the scene's exactly.
        Scene same = imported.scene;
        same.field = expected.field;
        same.invariant = expected.invariant;
        QCOMPARE(QString::fromStdString(testing::sceneDifference(same, expected)), QString());
    }

    /// XPPAUT's functions against their definitions in XPPAUT's source: heav(0) = 1, mod in [0, y).
    void functions_data()
    {
        QTest::addColumn<QString>("formula");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("expected");
        QTest::newRow("heav(-0.5)") << "heav(x)" << -0.5 << 0.0;
        QTest::newRow("heav(0)") << "heav(x)" << 0.0 << 1.0;
        QTest::newRow("heav(2)") << "heav(x)" << 2.0 << 1.0;
        QTest::newRow("sign(-3)") << "sign(x)" << -3.0 << -1.0;
        QTest::newRow("sign(0)") << "sign(x)" << 0.0 << 0.0;
        QTest::newRow("flr(2.7)") << "flr(x)" << 2.7 << 2.0;
        QTest::newRow("flr(-2.2)") << "flr(x)" << -2.2 << -3.0;
        QTest::newRow("flr(3)") << "flr(x)" << 3.0 << 3.0;
        QTest::newRow("flr(2.5)") << "flr(x)" << 2.5 << 2.0;
        QTest::newRow("flr(-2.5)") << "flr(x)" << -2.5 << -3.0;
        QTest::newRow("mod(7.5,2)") << "mod(x,2)" << 7.5 << 1.5;
        QTest::newRow("mod(-7.5,2)") << "mod(x,2)" << -7.5 << 0.5;
        QTest::newRow("mod(6,3)") << "mod(x,3)" << 6.0 << 0.0;
        QTest::newRow("not(0)") << "not(x)" << 0.0 << 1.0;
        QTest::newRow("not(2)") << "not(x)" << 2.0 << 0.0;
        QTest::newRow("x**2") << "x**2" << 3.0 << 9.0;
        QTest::newRow("ln, log, log10") << "ln(x)+log(x)-2*log10(x)*ln(10)" << 5.0 << 0.0;
        QTest::newRow("if") << "if(x>=1)then(10)else(20)" << 1.0 << 10.0;
        QTest::newRow("else") << "if(x>=1)then(10)else(20)" << 0.5 << 20.0;
    }

    void functions()
    {
        QFETCH(QString, formula);
        QFETCH(double, x);
        QFETCH(double, expected);
        const XppImport imported = importXpp("x'=" + formula.toStdString() + "\n");
        const std::unique_ptr<System> system = buildSystem(imported.scene.field);
        Vector state(1), rate(1);
        state[0] = x;
        system->evaluate(0, state, rate);
        QVERIFY2(std::abs(rate[0] - expected) <= 1e-13, qPrintable(QString::number(rate[0], 'g', 17)));
    }

    void refusals_data()
    {
        QTest::addColumn<QString>("ode");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("says");
        const QString head = "x'=y\ny'=-x\n"; // lines 1 and 2
        QTest::newRow("table") << head + "table f % 51 -25 25 exp(-t^2)\n" << 3 << "a table";
        QTest::newRow("markov") << head + "markov z 2\n{0} {0.1}\n" << 3 << "Markov";
        QTest::newRow("wiener") << head + "wiener w\n" << 3 << "Wiener";
        QTest::newRow("global") << head + "global 1 x-1 {x=0}\n" << 3 << "global flag";
        QTest::newRow("delay") << "x'=-delay(x,1)\n" << 1 << "delay";
        QTest::newRow("volterra") << "x(t)=exp(-t)+int{exp(-t)#x}\n" << 1 << "Volterra";
        QTest::newRow("volterra in a fixed quantity") << head + "u=int[1]{exp(-t)#x}\n" << 3 << "Volterra";
        QTest::newRow("ran") << "x'=ran(1)-0.5\n" << 1 << "randomness";
        QTest::newRow("normal") << head + "w=normal(0,1)\n" << 3 << "randomness";
        QTest::newRow("a map") << "x(t+1)=r*x*(1-x)\n" << 1 << "difference equation";
        QTest::newRow("a dae") << head + "0=x+y-1\n" << 3 << "algebraic";
        QTest::newRow("boundary") << head + "bdry x-1\n" << 3 << "boundary";
        QTest::newRow("an options file") << head + "option myfile.opt\n" << 3 << "no other file";
        QTest::newRow("include without #") << head + "include lib.inc\n" << 3 << "no other file";
        QTest::newRow("#include") << "#include lib.inc\n" + head << 1 << "no other file";
        QTest::newRow("meth=discrete") << head + "@ meth=discrete\n" << 3 << "map";
        QTest::newRow("meth=dorprin is discrete") << head + "@ meth=dorprin\n" << 3 << "is XPPAUT's discrete";
        QTest::newRow("an array equation") << "x[1..3]'=-x[j]\n" << 1 << "'x[1..3]' is an array";
        QTest::newRow("an array init") << head + "init x=1, y[0..1]=2\n" << 3 << "'y[0..1]' is an array";
        QTest::newRow("an array block") << head + "%[1..2]\nu[j]'=-u[j]\n%\n" << 3 << "array block";
        QTest::newRow("wien is wiener") << head + "wien w\n" << 3
                                        << "wien (XPPAUT's wiener, read by its first letters) is a Wiener process";
        QTest::newRow("tab is table") << head + "tab f % 3 0 1 t\n" << 3
                                      << "tab (XPPAUT's table, read by its first letters) is a table";
        QTest::newRow("vector") << head + "vector z=x,y\n" << 3 << "a vector of formulas";
        QTest::newRow("group") << head + "group g 2\n" << 3 << "a group of lines";
        QTest::newRow("variable twice") << "x'=1\nX'=2\n" << 2 << "already declared on line 1";
        QTest::newRow("init without its equation") << "x'=1\ninit q=2\n" << 2 << "init q: not a variable";
        QTest::newRow("functions calling each other") << "f(a)=g(a)+1\ng(b)=f(b)*2\nx'=f(x)\n" << 1 << "uses itself";
        QTest::newRow("fixed quantity uses itself") << "w=w+1\nx'=w\n" << 1 << "uses itself";
        QTest::newRow("t0 + total overflows") << "x'=-x\n@ total=1e308, t0=1e308\n" << 2 << "not a finite time";
        QTest::newRow("more than a million frames") << "x'=-x\n@ total=1e9, dt=1e-9\n" << 2 << "million frames";
        QString many;
        for (int i = 1; i <= 65; ++i)
            many += QString("x%1'=-x%1\n").arg(i);
        QTest::newRow("65 equations") << many << 65 << "more than 64 equations";
        QTest::newRow("unknown method") << head + "@ dt=0.1\n@ meth=leapfrog\n" << 4 << "not one of XPPAUT's methods";
        QTest::newRow("unknown name") << "x'=-k*x\n" << 1 << "unknown name 'k'";
        QTest::newRow("unknown function") << "x'=erf(x)\n" << 1 << "erf";
        QTest::newRow("wrong arity") << "f(a,b)=a+b\nx'=f(x)\n" << 2 << "takes 2 arguments";
        QTest::newRow("function calls itself") << "f(a)=f(a)+1\nx'=f(x)\n" << 1 << "uses itself";
        QTest::newRow("declared twice") << "x'=a\npar a=1\npar A=2\n" << 3 << "already declared on line 2";
        QTest::newRow("init of a parameter") << "x'=a\npar a=1\ninit a=2\n" << 3 << "not a variable";
        QTest::newRow("bad number") << "x'=a\npar a=1.5.5\n" << 2 << "expected a number";
        QTest::newRow("infinite number") << "x'=a\npar a=1e999\n" << 2 << "not a finite number";
        QTest::newRow("par without value") << "x'=a\npar a\n" << 2 << "expected name=value";
        QTest::newRow("control character") << head + "par a=1\x01\n" << 3 << "control character";
        QTest::newRow("no equation") << "par a=1\n@ total=10\n" << 0 << "no differential equation";
        QTest::newRow("empty formula") << "x'=\n" << 1 << "empty";
        QTest::newRow("= in a formula") << "x'=x=1\n" << 1 << "'=='";
        QTest::newRow("unreadable line") << head + "zap this now\n" << 3 << "cannot read";
        QTest::newRow("read by its first letter") << head + "what is this\n" << 3 << "what (XPPAUT's wiener";
        QTest::newRow("dt=0") << head + "@ dt=0\n" << 3 << "dt";
        QTest::newRow("xp not a variable") << head + "@ xp=q\n" << 3 << "not a variable";
        QTest::newRow("a view the scene refuses") << head + "@ xlo=2, xhi=1\n" << 3 << "view.x";
        QTest::newRow("a reserved name") << "sin'=1\n" << 1 << "XPPAUT's own";
        QTest::newRow("unclosed parenthesis") << "x'=(1+x\n" << 1 << "not closed";
        QTest::newRow("too long once inlined")
            << "f1(a)=a+a+a+a\nf2(a)=f1(f1(a))\nf3(a)=f2(f2(a))\nf4(a)=f3(f3(a))\nx'=f4(f4(x))\n" << 5 << "longer than";
        QTest::newRow("bad scene comment") << head + "# fieldlab-scene: {nope\n" << 3 << "JSON";
        QTest::newRow("scene comment key") << head + "# fieldlab-scene: {\"field\": {\"rhs\": [\"1\"]}}\n" << 3
                                           << "field.rhs";
        QTest::newRow("scene comment value") << head + "# fieldlab-scene: {\"show\": {\"arrows\": 3}}\n" << 3
                                             << "show.arrows";
    }

    void refusals()
    {
        QFETCH(QString, ode);
        QFETCH(int, line);
        QFETCH(QString, says);
        try {
            importXpp(ode.toStdString());
            QFAIL("imported");
        } catch (const XppError &e) {
            qInfo("%s", e.what());
            QCOMPARE(e.line(), line);
            QVERIFY2(QString(e.what()).contains(says), e.what());
            if (line > 0)
                QVERIFY(QString(e.what()).startsWith(QString("line %1: ").arg(line)));
        }
    }

    /// What is translated loosely is said, line by line, never dropped without a word.
    void notes()
    {
        const XppImport imported = importXpp("x'=y\ny'=-x\naux e=x^2+y^2\naux f=x\n@ meth=gear, bound=100, nplot=2, ntst=50\n"
                                             "@ xp=t\n@ meth=G\n");
        QStringList notes;
        for (const std::string &n : imported.notes)
            notes << QString::fromStdString(n);
        qInfo("%s", qPrintable(notes.join("\n")));
        const QStringList expected = {"line 5: @ nplot, ntst", "line 7: @ meth=g: XPPAUT's Gear", "line 5: @ bound",
                                      "line 6: @ xp=t", "line 3: aux e", "line 4: aux f",
                                      "line 7: @ meth=g is XPPAUT's gear (XPPAUT reads a method by its first letter): bdf"};
        QCOMPARE(notes.size(), expected.size());
        for (const QString &start : expected)
            QVERIFY2(std::any_of(notes.begin(), notes.end(), [&](const QString &n) { return n.startsWith(start); }),
                     qPrintable(start));
        QCOMPARE(QString::fromStdString(imported.scene.integrators.at(0).solver.method), QString("bdf"));
        QCOMPARE(QString::fromStdString(imported.scene.invariant), QString("x^2+y^2"));
    }

    void roundTrip_data()
    {
        QTest::addColumn<QString>("json");
        QTest::newRow("the guide's complete example") << quoted("{'fieldlab': 1, 'title': 'A typed oscillator',"
                " 'description': 'An oscillator typed by hand.\\nTwo lines, \\'quoted\\'.',"
                " 'field': {'kind': 'expression', 'variables': ['x', 'v'], 'rhs': ['v', '-w^2*x'], 'parameters': {'w': 2},"
                " 'ranges': {'w': [0.5, 4]}, 'exact': ['x0*cos(w*(t-t0)) + v0/w*sin(w*(t-t0))',"
                " '-x0*w*sin(w*(t-t0)) + v0*cos(w*(t-t0))']},"
                " 'view': {'x': [-1.5, 1.5], 'y': [-3, 3], 'axes': [0, 1], 'log': [false, false]},"
                " 'seeds': [[1, 0], [0.5, 0]], 'time': {'t0': 0, 't1': 10, 'frame': 0.02, 'direction': 'one-way'},"
                " 'integrators': [{'method': 'euler', 'h': 0.01, 'color': '#d55e00'},"
                " {'method': 'rk4', 'h': 0.05, 'adaptive': true, 'norm': 'absolute', 'tol': 1e-6, 'hmin': 1e-9, 'hmax': 0.5},"
                " {'method': 'dopri5', 'adaptive': true, 'atol': 1e-8, 'rtol': 1e-8, 'max_steps': 100000},"
                " {'method': 'implicit-midpoint', 'h': 0.05, 'newton': 'linearized', 'enabled': false},"
                " {'method': 'radau5', 'atol': 1e-10, 'rtol': 1e-10, 'expect': 'ok'}],"
                " 'show': {'arrows': true, 'streamlines': false, 'exact': true, 'steps': false, 'error': false,"
                " 'nullclines': false, 'equilibria': true, 'manifolds': false, 'periods': false},"
                " 'invariant': 'v^2/2 + w^2*x^2/2'}");
        QTest::newRow("one integrator, XPPAUT's words") << quoted("{'fieldlab': 1, 'title': 'Van der Pol',"
                " 'field': {'kind': 'expression', 'rhs': ['y', 'mu*(1 - x^2)*y - x'], 'parameters': {'mu': 1.5}},"
                " 'view': {'x': [-3, 3], 'y': [-4, 4]}, 'seeds': [[2, 0]], 'time': {'t0': 0.5, 't1': 20.1, 'frame': 0.05},"
                " 'integrators': [{'method': 'dopri5', 'h': 0.001, 'atol': 1e-9, 'rtol': 1e-7, 'hmax': 0.25, 'max_steps': 5000}],"
                " 'marks': [{'at': [0, 0], 'label': 'origin'}]}");
        QTest::newRow("backward, 1-D, automatic first step") << quoted("{'fieldlab': 1, 'title': 'decay',"
                " 'field': {'kind': 'expression', 'variables': ['u'], 'rhs': ['-k*u + sin(_pi*t)'], 'parameters': {'k': 0.3}},"
                " 'view': {'axes': [0, 0], 'aspect': 'free'}, 'seeds': [[1]], 'time': {'t0': 2, 't1': -3, 'frame': 0.1},"
                " 'integrators': [{'method': 'bs23', 'h': 0, 'adaptive': true, 'atol': 0, 'rtol': 1e-6}]}");
        QTest::newRow("no seed, no integrator, geometric frames") << quoted("{'fieldlab': 1, 'title': 'empty',"
                " 'field': {'kind': 'expression', 'rhs': ['-x && y', 'x || y']}, 'seeds': [],"
                " 'time': {'t0': 0, 't1': 100, 'frames': 'geometric', 'first_frame': 0.1, 'frame_count': 31}, 'integrators': []}");
        QTest::newRow("lesson texts, second order") << quoted("{'fieldlab': 1, 'title': 'spring',"
                " 'what_to_do': 'Drag the seed.', 'what_to_look_for': 'Ellipses.',"
                " 'field': {'kind': 'expression', 'variables': ['q', 'p'], 'rhs': ['p', '-q'], 'second_order': true},"
                " 'seeds': [[1, 0]], 'time': {'t1': 0.30000000000000004, 'frame': 0.01},"
                " 'integrators': [{'method': 'verlet', 'h': 0.01}], 'invariant': '(q^2 + p^2)/2'}");
    }

    void roundTrip()
    {
        QFETCH(QString, json);
        const Scene original = scene(json.toUtf8().constData());
        const std::string ode = exportXpp(original);
        const XppImport back = importXpp(ode, "not this title");
        QCOMPARE(QString::fromStdString(testing::sceneDifference(back.scene, original)), QString());
        QCOMPARE(QString::fromStdString(serializeScene(back.scene)), QString::fromStdString(serializeScene(original)));
        // And again: the text is a fixed point.
        QCOMPARE(QString::fromStdString(exportXpp(back.scene)), QString::fromStdString(ode));
    }

    /// A preset is written as its formulas, and reads back to the same runs.
    void presetAsFormulas()
    {
        Scene original = loadSceneFile(FIELDLAB_SCENES_DIR "/07-van-der-pol.json");
        const XppImport back = importXpp(exportXpp(original));
        QVERIFY(std::holds_alternative<ExpressionDef>(back.scene.field));
        std::size_t samples = 0;
        const double difference = runDifference(back.scene, original, &samples);
        qInfo("%zu samples, largest relative difference %.3g", samples, difference);
        QVERIFY(difference <= 1e-12);
    }

    void exportRefusals_data()
    {
        QTest::addColumn<QString>("json");
        QTest::addColumn<QString>("says");
        QTest::newRow("drawn") << quoted("{'fieldlab': 1, 'field': {'kind': 'drawn', 'strokes': [[[0, 0], [1, 0]]]}}")
                               << "field: a drawn field";
        QTest::newRow("particles") << quoted("{'fieldlab': 1, 'field': {'kind': 'particles', 'particles': [{'x': [0, 0]}]}}")
                                   << "field: a particle scene";
        QTest::newRow("conditional") << quoted("{'fieldlab': 1, 'field': {'kind': 'expression', 'rhs': ['x > 0 ? -1 : 1', 'y']}}")
                                     << "field.rhs[0]: the conditional";
        QTest::newRow("rint") << quoted("{'fieldlab': 1, 'field': {'kind': 'expression', 'rhs': ['y', 'rint(x)']}}")
                              << "field.rhs[1]: the function rint";
        QTest::newRow("reserved name") << quoted("{'fieldlab': 1, 'field': {'kind': 'expression', 'variables': ['x', 'heav'],"
                " 'rhs': ['heav', '-x']}}") << "field.variables[1]: 'heav'";
        QTest::newRow("names by case") << quoted("{'fieldlab': 1, 'field': {'kind': 'expression', 'rhs': ['a*y', '-A*x'],"
                " 'parameters': {'a': 1, 'A': 2}}}") << "field.parameters.a: 'a'";
    }

    void exportRefusals()
    {
        QFETCH(QString, json);
        QFETCH(QString, says);
        try {
            exportXpp(scene(json.toUtf8().constData()));
            QFAIL("exported");
        } catch (const std::invalid_argument &e) {
            qInfo("%s", e.what());
            QVERIFY2(QString(e.what()).startsWith(says), e.what());
        }
    }

    void file()
    {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fieldlab_test_xpp";
        std::filesystem::create_directories(dir);
        const std::filesystem::path path = dir / "pendulum.ode";
        std::ofstream(path) << "x'=y\ny'=-sin(x)\ninit x=1\n";
        const XppImport imported = loadXppFile(path.string());
        QCOMPARE(QString::fromStdString(imported.scene.title), QString("pendulum"));
        try {
            loadXppFile(dir.string());
            QFAIL("a directory was read");
        } catch (const XppError &e) {
            QCOMPARE(e.line(), 0);
            QVERIFY2(QString(e.what()).contains("directory"), e.what());
        }
        XppLimits small;
        small.fileBytes = 10;
        QVERIFY_THROWS_EXCEPTION(XppError, loadXppFile(path.string(), small));
        // Bounded as a scene file is (8 MiB), imported or opened: 1.1 MB of comments is read both ways.
        const std::filesystem::path commented = dir / "commented.ode";
        {
            std::ofstream out(commented);
            for (int k = 0; k < 100; ++k)
                out << '#' << std::string(11000, 'c') << '\n';
            out << "x'=y\ny'=-x\n";
        }
        QVERIFY(std::filesystem::file_size(commented) > (1u << 20));
        QCOMPARE(loadXppFile(commented.string()).scene.seeds.size(), std::size_t(1));
        QCOMPARE(loadSceneFile(commented.string()).seeds.size(), std::size_t(1));
        // The scene loader imports a .ode (any case) itself, so every command opens one; the notes
        // come with it, and a refusal is a SceneError naming the line.
        const std::filesystem::path upper = dir / "Pendulum.ODE";
        std::ofstream(upper) << "x'=y\ny'=-sin(x)\ninit x=1\n@ nplot=1\n";
        std::vector<std::string> notes;
        const Scene loaded = loadSceneFile(upper.string(), {}, &notes);
        QCOMPARE(serializeScene(loaded).substr(serializeScene(loaded).find("\"field\"")),
                 serializeScene(imported.scene).substr(serializeScene(imported.scene).find("\"field\"")));
        QCOMPARE(notes.size(), std::size_t(1));
        QVERIFY(notes[0].rfind("line 4: @ nplot", 0) == 0);
        std::ofstream(path) << "x'=y\ny'=-x\nmarkov z 2\n";
        try {
            loadSceneFile(path.string());
            QFAIL("a refused .ode was loaded");
        } catch (const SceneError &e) {
            QVERIFY2(QString(e.what()).startsWith("line 3: markov"), e.what());
        }
        std::filesystem::remove_all(dir);
    }
};

QTEST_APPLESS_MAIN(TestXppImport)
#include "test_xpp_import.moc"
