#pragma once
// Scene files: JSON, version 1. Untrusted input (teachers share them): every size is bounded, every
// error names its JSON path, and nothing in a file can run code or read another file.

#include "fieldlab/scene.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace fieldlab {

/// A refused scene file: `path` is the JSON path of the offending value ("integrators[2].h").
class SceneError : public std::runtime_error {
public:
    SceneError(const std::string &path, const std::string &message);
    const std::string &path() const { return m_path; }
    const std::string &reason() const { return m_reason; }

private:
    std::string m_path, m_reason;
};

/// The bounds a scene file must respect.
struct SceneLimits {
    std::size_t fileBytes = 8u << 20;      ///< 8 MiB
    std::size_t nesting = 32;              ///< depth of JSON arrays and objects
    std::size_t seeds = 10000;
    std::size_t integrators = 32;
    std::size_t strokes = 1000;
    std::size_t strokePoints = 100000;     ///< points of all strokes together
    std::size_t textLength = 10000;        ///< title, description, what_to_do, what_to_look_for
    std::size_t dimension = 64;            ///< state components of a typed field
    std::size_t particles = 20000;
    std::size_t effects = 100000;          ///< springs included
};

constexpr int kSceneFormatVersion = 1;

/// Parses a scene from JSON text. Throws SceneError; never returns a half-read scene.
Scene parseScene(const std::string &text, const SceneLimits &limits = {});

/// The scene as JSON text (pretty-printed, keys in the documented order).
std::string serializeScene(const Scene &scene);

/// The bytes of an input file: a regular file of at most maxBytes. Throws SceneError with path ""
/// saying why not (missing, a directory, not a regular file, too large, unreadable).
std::string readInputFile(const std::string &fileName, std::size_t maxBytes);

/// Reads and parses a file. Throws SceneError with path "" for I/O problems (missing, a directory,
/// unreadable, too large). A name ending in .ode (any case) is an XPPAUT file, imported
/// (loadXppFile) within the same limits (a file over fileBytes refused with the same message), so
/// that every command that opens a scene opens one: its refusal is a SceneError
/// with path "" naming the line, and what the import translated loosely goes to notes when given.
Scene loadSceneFile(const std::string &fileName, const SceneLimits &limits = {},
                    std::vector<std::string> *notes = nullptr);

/// Writes atomically: a temporary file beside the target, flushed, then renamed over it, so a
/// failure leaves the old file intact. Throws SceneError saying why.
void saveSceneFile(const std::string &fileName, const Scene &scene);

} // namespace fieldlab
