#pragma once
// Field-by-field comparison of two scenes, doubles bit for bit. Returns the first difference in
// words ("integrators[1].solver.h: 0.1 vs 0.10000000000000001"), or "" when the scenes are equal.

#include "fieldlab/scene.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace fieldlab::testing {

inline std::string exactText(double d)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g (0x%016llx)", d,
                  static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(d)));
    return buffer;
}

/// Collects the first difference; later ones are ignored.
class SceneDiff {
public:
    const std::string &first() const { return m_first; }

    void number(const std::string &path, double a, double b)
    {
        if (std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b))
            note(path, exactText(a) + " vs " + exactText(b));
    }
    void integer(const std::string &path, long long a, long long b)
    {
        if (a != b)
            note(path, std::to_string(a) + " vs " + std::to_string(b));
    }
    void text(const std::string &path, const std::string &a, const std::string &b)
    {
        if (a != b)
            note(path, "'" + a + "' vs '" + b + "'");
    }
    void flag(const std::string &path, bool a, bool b) { integer(path, a, b); }

    void numbers(const std::string &path, const std::vector<double> &a, const std::vector<double> &b)
    {
        integer(path + ".size", (long long)a.size(), (long long)b.size());
        for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
            number(path + "[" + std::to_string(i) + "]", a[i], b[i]);
    }
    void texts(const std::string &path, const std::vector<std::string> &a, const std::vector<std::string> &b)
    {
        integer(path + ".size", (long long)a.size(), (long long)b.size());
        for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
            text(path + "[" + std::to_string(i) + "]", a[i], b[i]);
    }
    void parameters(const std::string &path, const std::map<std::string, double> &a,
                    const std::map<std::string, double> &b)
    {
        integer(path + ".size", (long long)a.size(), (long long)b.size());
        for (const auto &[name, value] : a) {
            const auto it = b.find(name);
            if (it == b.end())
                note(path + "." + name, "only in the first");
            else
                number(path + "." + name, value, it->second);
        }
    }

private:
    void note(const std::string &path, const std::string &what)
    {
        if (m_first.empty())
            m_first = path + ": " + what;
    }
    std::string m_first;
};

inline void compareField(SceneDiff &d, const FieldDef &a, const FieldDef &b)
{
    d.integer("field.kind (variant index)", (long long)a.index(), (long long)b.index());
    if (a.index() != b.index())
        return;
    if (const auto *pa = std::get_if<PresetFieldDef>(&a)) {
        const auto &pb = std::get<PresetFieldDef>(b);
        d.text("field.name", pa->name, pb.name);
        d.parameters("field.parameters", pa->parameters, pb.parameters);
    } else if (const auto *ea = std::get_if<ExpressionDef>(&a)) {
        const auto &eb = std::get<ExpressionDef>(b);
        d.texts("field.variables", ea->variables, eb.variables);
        d.texts("field.rhs", ea->rhs, eb.rhs);
        d.parameters("field.parameters", ea->parameters, eb.parameters);
        d.integer("field.ranges.size", (long long)ea->ranges.size(), (long long)eb.ranges.size());
        for (const auto &[name, range] : ea->ranges) {
            const auto it = eb.ranges.find(name);
            if (it == eb.ranges.end()) {
                d.text("field.ranges." + name, "given", "absent");
                continue;
            }
            d.number("field.ranges." + name + "[0]", range[0], it->second[0]);
            d.number("field.ranges." + name + "[1]", range[1], it->second[1]);
        }
        d.texts("field.exact", ea->exact, eb.exact);
    } else if (const auto *da = std::get_if<DrawnFieldDef>(&a)) {
        const auto &db = std::get<DrawnFieldDef>(b);
        d.integer("field.strokes.size", (long long)da->strokes.size(), (long long)db.strokes.size());
        for (std::size_t s = 0; s < std::min(da->strokes.size(), db.strokes.size()); ++s) {
            const std::string sp = "field.strokes[" + std::to_string(s) + "]";
            d.integer(sp + ".size", (long long)da->strokes[s].size(), (long long)db.strokes[s].size());
            for (std::size_t k = 0; k < std::min(da->strokes[s].size(), db.strokes[s].size()); ++k)
                for (std::size_t c = 0; c < 2; ++c)
                    d.number(sp + "[" + std::to_string(k) + "][" + std::to_string(c) + "]", da->strokes[s][k][c],
                             db.strokes[s][k][c]);
        }
        d.number("field.radius", da->radius, db.radius);
        d.number("field.speed", da->speed, db.speed);
    }
    // Another kind: the serialized texts, compared by the caller, stand for it.
}

inline void compareIntegrator(SceneDiff &d, const std::string &p, const IntegratorDef &a, const IntegratorDef &b)
{
    const SolverDef &s = a.solver, &t = b.solver;
    d.text(p + ".method", s.method, t.method);
    d.number(p + ".h", s.h, t.h);
    d.flag(p + ".adaptive", s.adaptive, t.adaptive);
    d.integer(p + ".norm", (long long)s.tolerance.mode, (long long)t.tolerance.mode);
    d.number(p + ".tol", s.tolerance.tol, t.tolerance.tol);
    d.number(p + ".atol", s.tolerance.atol, t.tolerance.atol);
    d.number(p + ".rtol", s.tolerance.rtol, t.tolerance.rtol);
    d.number(p + ".hmin", s.hmin, t.hmin);
    d.number(p + ".hmax", s.hmax, t.hmax);
    d.integer(p + ".newton", (long long)s.newton.mode, (long long)t.newton.mode);
    d.integer(p + ".newton.maxIterations", s.newton.maxIterations, t.newton.maxIterations);
    d.number(p + ".newton.tolerance", s.newton.tolerance, t.newton.tolerance);
    d.number(p + ".newton.maxContraction", s.newton.maxContraction, t.newton.maxContraction);
    d.integer(p + ".max_steps", s.maxSteps, t.maxSteps);
    d.text(p + ".color", a.color, b.color);
    d.flag(p + ".enabled", a.enabled, b.enabled);
    d.text(p + ".expect", a.expect, b.expect);
}

/// The first difference between two scenes, or "".
inline std::string sceneDifference(const Scene &a, const Scene &b)
{
    SceneDiff d;
    d.text("title", a.title, b.title);
    d.text("description", a.description, b.description);
    d.text("what_to_do", a.whatToDo, b.whatToDo);
    d.text("what_to_look_for", a.whatToLookFor, b.whatToLookFor);
    compareField(d, a.field, b.field);
    for (std::size_t k = 0; k < 2; ++k) {
        const std::string i = "[" + std::to_string(k) + "]";
        d.number("view.x" + i, a.view.x[k], b.view.x[k]);
        d.number("view.y" + i, a.view.y[k], b.view.y[k]);
        d.integer("view.axes" + i, a.view.axes[k], b.view.axes[k]);
        d.flag("view.log" + i, a.view.logScale[k], b.view.logScale[k]);
    }
    d.integer("view.aspect", int(a.view.aspect), int(b.view.aspect));
    d.integer("seeds.size", (long long)a.seeds.size(), (long long)b.seeds.size());
    for (std::size_t i = 0; i < std::min(a.seeds.size(), b.seeds.size()); ++i)
        d.numbers("seeds[" + std::to_string(i) + "]", a.seeds[i], b.seeds[i]);
    d.number("time.t0", a.time.t0, b.time.t0);
    d.number("time.t1", a.time.t1, b.time.t1);
    d.number("time.frame", a.time.frame, b.time.frame);
    d.integer("time.frames", int(a.time.frames), int(b.time.frames));
    d.number("time.first_frame", a.time.firstFrame, b.time.firstFrame);
    d.integer("time.frame_count", (long long)a.time.frameCount, (long long)b.time.frameCount);
    d.integer("integrators.size", (long long)a.integrators.size(), (long long)b.integrators.size());
    for (std::size_t i = 0; i < std::min(a.integrators.size(), b.integrators.size()); ++i)
        compareIntegrator(d, "integrators[" + std::to_string(i) + "]", a.integrators[i], b.integrators[i]);
    d.flag("show.arrows", a.show.arrows, b.show.arrows);
    d.flag("show.streamlines", a.show.streamlines, b.show.streamlines);
    d.flag("show.exact", a.show.exact, b.show.exact);
    d.flag("show.steps", a.show.steps, b.show.steps);
    d.flag("show.error", a.show.error, b.show.error);
    d.integer("marks.size", (long long)a.marks.size(), (long long)b.marks.size());
    for (std::size_t i = 0; i < std::min(a.marks.size(), b.marks.size()); ++i) {
        const std::string path = "marks[" + std::to_string(i) + "]";
        d.numbers(path + ".at", {a.marks[i].at[0], a.marks[i].at[1]}, {b.marks[i].at[0], b.marks[i].at[1]});
        d.text(path + ".label", a.marks[i].label, b.marks[i].label);
    }
    return d.first();
}

} // namespace fieldlab::testing
