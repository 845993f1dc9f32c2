#pragma once
// XPPAUT's ODE files (.ode) read into a scene with a typed field, and a scene written back as one.
// Untrusted input like a scene file: bounded, every refusal names its line and what is wrong, and
// what the format says but a scene cannot hold (tables, delays, noise, …) is refused, never dropped.

#include "fieldlab/scene.h"
#include "fieldlab/scene_file.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldlab {

/// A refused .ode file: line() is the 1-based line of the offence (0: the file as a whole).
class XppError : public std::runtime_error {
public:
    XppError(int line, const std::string &message);
    int line() const { return m_line; }
    const std::string &reason() const { return m_reason; }

private:
    int m_line;
    std::string m_reason;
};

/// The bounds an .ode file must respect, and (scene) those of the scene it becomes.
struct XppLimits {
    /// A scene file's 8 MiB: the same file opens as a scene (loadSceneFile) or as an import.
    std::size_t fileBytes = SceneLimits{}.fileBytes;
    std::size_t lines = 20000;         ///< physical lines
    std::size_t lineBytes = 16384;     ///< a logical line, continuations joined
    std::size_t declarations = 1024;   ///< parameters, functions, derived and fixed quantities
    std::size_t nesting = 64;          ///< parentheses, and user functions calling each other
    SceneLimits scene;                 ///< what the scene it makes must respect (parseScene's)
};

/// What an import gives: the scene, and what was translated in a way worth saying (one line each,
/// "line 12: @ bound=1000: …"), for the CLI's standard error and the window's message.
struct XppImport {
    Scene scene;
    std::vector<std::string> notes;
};

/// Reads an .ode text: `x'=…`, `dx/dt=…`, `par`, `number`, `init` (and `x(0)=…`), `!name=…`
/// derived parameters, `f(a,b)=…` user functions, `name=…` fixed quantities, `aux`, `#` comments,
/// `\` continuations, `done`, and the `@` options a scene has (total, t0, dt, nout, xlo, xhi, ylo,
/// yhi, xp, yp, meth, maxstor, tol, atol, dtmin, dtmax, bound). The field is typed: user
/// functions, derived parameters and fixed quantities are inlined into the right-hand sides. The
/// scene passes the scene file's own checks (parseScene). Throws XppError.
XppImport importXpp(const std::string &text, const std::string &title = "Untitled",
                    const XppLimits &limits = {});

/// Whether fileName names an XPPAUT file: it ends in ".ode", in any case (XPPAUT's own examples
/// are lowercase; files copied from Windows are often not).
bool isXppFileName(const std::string &fileName);

/// Reads an .ode file (a regular file within limits.fileBytes); the title is the file's name
/// without its folder and extension. Throws XppError (line 0 for the file itself).
XppImport loadXppFile(const std::string &fileName, const XppLimits &limits = {});

/// The scene as an .ode text XPPAUT reads: the equations, `par`, `init`, `aux` (the invariant) and
/// an `@` line of the first integrator and the view; what XPPAUT has no words for (the title, more
/// seeds and integrators, colours, what is shown) rides in one `# fieldlab-scene: {…}` comment, so
/// that importXpp gives the scene back exactly. Preset fields are written as their formulas;
/// drawn and particle fields, and expressions XPPAUT cannot say (`?:`, `rint`, …), are refused:
/// throws std::invalid_argument naming the scene key and why.
std::string exportXpp(const Scene &scene);

} // namespace fieldlab
