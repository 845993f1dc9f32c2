#pragma once
// File ▸ Export Data: every run the engine holds as CSV, one row per sample — integrator index,
// method, seed index, t, then the state's components, numbers to 17 significant digits (they
// read back to the same doubles).

#include <QString>

#include <string>
#include <vector>

namespace fieldlab {

class ComputeEngine;
struct Scene;

/// Writes fileName atomically (a failed export leaves an earlier file as it was). variables: the
/// field's names for the header's state columns. False with "<file>: <reason>" when it cannot.
bool writeRunsCsv(const QString &fileName, const Scene &scene, const std::vector<std::string> &variables,
                  const ComputeEngine &engine, QString *error = nullptr);

} // namespace fieldlab
