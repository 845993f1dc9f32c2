// One entry of a scene file's "integrators": its read/write pair.

#include "scene_codec.h"

#include "fieldlab/integrator.h"
#include "fieldlab/methods.h"
#include "fieldlab/run_stats.h"

#include <cmath>
#include <cstdint>

namespace fieldlab::codec {

IntegratorDef readIntegrator(const Reader &r, const Json &v, const std::string &path)
{
    r.requireObject(v, path);
    r.allowKeys(v, path, {"method", "h", "adaptive", "norm", "tol", "atol", "rtol", "hmin", "hmax", "newton",
                          "max_steps", "color", "enabled", "expect"});
    IntegratorDef def;
    SolverDef &s = def.solver;
    s.method = r.string(r.require(v, "method", path), join(path, "method"), 64);
    const MethodInfo *info = findMethod(s.method);
    if (info == nullptr)
        throw SceneError(join(path, "method"), "unknown method '" + s.method + "'");
    const Json *h = r.find(v, "h");
    const Json *tol = r.find(v, "tol"), *atol = r.find(v, "atol"), *rtol = r.find(v, "rtol");
    // One rule with the CLI and the window (adaptiveByDefault): files written by the window always
    // say "adaptive", so only hand-written ones take the default.
    StepSettings given;
    if (const Json *a = r.find(v, "adaptive"))
        given.adaptive = r.boolean(*a, join(path, "adaptive"));
    given.step = h != nullptr;
    given.tolerance = tol != nullptr || atol != nullptr || rtol != nullptr;
    const StepChoice choice = chooseStepControl(*info, given);
    if (choice.problem != StepProblem::None) {
        static const StepSettingNames names{R"("h")", R"("adaptive": true)", R"("adaptive": false)"};
        const std::string where = choice.problem == StepProblem::NoFixedMode ||
                                          choice.problem == StepProblem::NoAdaptiveMode ? join(path, "adaptive")
                                  : choice.problem == StepProblem::ToleranceWithoutStep ? path
                                                                                        : join(path, "h");
        throw SceneError(where, stepProblemText(choice.problem, s.method, names));
    }
    s.adaptive = choice.adaptive;
    if (h != nullptr)
        s.h = s.adaptive && h->is_number() && h->get<double>() == 0 ? 0.0 : r.positive(*h, join(path, "h"));
    else
        s.h = 0;
    if (tol)
        s.tolerance.tol = r.positive(*tol, join(path, "tol"));
    if (atol) {
        s.tolerance.atol = r.number(*atol, join(path, "atol"));
        if (s.tolerance.atol < 0)
            throw SceneError(join(path, "atol"), "must not be negative");
    }
    if (rtol) {
        s.tolerance.rtol = r.number(*rtol, join(path, "rtol"));
        if (s.tolerance.rtol < 0)
            throw SceneError(join(path, "rtol"), "must not be negative");
    }
    s.tolerance.mode = (tol && !atol && !rtol) ? ToleranceMode::Absolute : ToleranceMode::Mixed;
    if (const Json *norm = r.find(v, "norm")) {
        const std::string n = r.string(*norm, join(path, "norm"), 16);
        if (n == "absolute")
            s.tolerance.mode = ToleranceMode::Absolute;
        else if (n == "mixed")
            s.tolerance.mode = ToleranceMode::Mixed;
        else
            throw SceneError(join(path, "norm"), "must be 'absolute' or 'mixed'");
    }
    if (s.tolerance.mode == ToleranceMode::Mixed && s.tolerance.atol == 0 && s.tolerance.rtol == 0)
        throw SceneError(join(path, "atol"), "atol and rtol cannot both be zero");
    if (const Json *hmin = r.find(v, "hmin"))
        s.hmin = r.positive(*hmin, join(path, "hmin"));
    if (const Json *hmax = r.find(v, "hmax"))
        s.hmax = r.positive(*hmax, join(path, "hmax"));
    if (s.hmin > s.hmax)
        throw SceneError(join(path, "hmin"), "must not exceed hmax");
    if (const Json *newton = r.find(v, "newton")) {
        const std::string n = r.string(*newton, join(path, "newton"), 16);
        if (!parseNewtonMode(n, s.newton.mode))
            throw SceneError(join(path, "newton"), "must be 'full' or 'linearized'");
    }
    if (const Json *maxSteps = r.find(v, "max_steps")) {
        const double m = r.positive(*maxSteps, join(path, "max_steps"));
        if (m != std::floor(m) || m > 1e9)
            throw SceneError(join(path, "max_steps"), "must be a whole number up to 1e9");
        s.maxSteps = std::int64_t(m);
    }
    if (const Json *color = r.find(v, "color")) {
        def.color = r.string(*color, join(path, "color"), 16);
        const bool valid = def.color.size() == 7 && def.color[0] == '#' &&
                           def.color.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
        if (!valid)
            throw SceneError(join(path, "color"), "must be a colour '#rrggbb'");
    }
    if (const Json *enabled = r.find(v, "enabled"))
        def.enabled = r.boolean(*enabled, join(path, "enabled"));
    if (const Json *expect = r.find(v, "expect")) {
        def.expect = r.string(*expect, join(path, "expect"), 32);
        bool known = false;
        for (RunStatus status : {RunStatus::Ok, RunStatus::NonFinite, RunStatus::StepUnderflow, RunStatus::MaxSteps,
                                 RunStatus::NewtonFailure, RunStatus::SingularMatrix})
            known |= def.expect == runStatusName(status);
        if (!known)
            throw SceneError(join(path, "expect"), "unknown run status '" + def.expect + "'");
    }
    if (auto problem = validateSolverDef(s)) {
        // "rtol: …" names a key of this integrator: integrators[i].rtol.
        const auto colon = problem->find(": ");
        const std::string key = problem->substr(0, colon);
        if (colon != std::string::npos && !key.empty() && key.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos)
            throw SceneError(join(path, key), problem->substr(colon + 2));
        throw SceneError(path, *problem);
    }
    return def;
}

OJson writeIntegrator(const IntegratorDef &def)
{
    const SolverDef &s = def.solver;
    OJson j = OJson::object();
    j["method"] = s.method;
    j["h"] = s.h;
    j["adaptive"] = s.adaptive;
    j["norm"] = s.tolerance.mode == ToleranceMode::Absolute ? "absolute" : "mixed";
    j["tol"] = s.tolerance.tol;
    j["atol"] = s.tolerance.atol;
    j["rtol"] = s.tolerance.rtol;
    j["hmin"] = s.hmin;
    if (std::isfinite(s.hmax))
        j["hmax"] = s.hmax;
    j["newton"] = newtonModeName(s.newton.mode);
    j["max_steps"] = s.maxSteps;
    if (!def.color.empty())
        j["color"] = def.color;
    j["enabled"] = def.enabled;
    j["expect"] = def.expect;
    return j;
}

} // namespace fieldlab::codec
