#pragma once
// How a run ended, in words for the window and its pictures: "non-finite" as the CLI and the scene
// files spell it (runStatusName), or its translation once a translator is installed.

#include "fieldlab/integrator.h"

#include <QString>

namespace fieldlab {

/// The run status in the installed language ("ok", "non-finite", …; « non fini » in French).
QString runStatusLabel(RunStatus status);

} // namespace fieldlab
