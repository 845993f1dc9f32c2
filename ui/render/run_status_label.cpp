#include "render/run_status_label.h"

#include <QCoreApplication>

namespace fieldlab {

QString runStatusLabel(RunStatus status)
{
    // The English text is the status's name of the CLI and the scene files (runStatusName).
    switch (status) {
    case RunStatus::Ok: return QCoreApplication::translate("RunStatus", "ok");
    case RunStatus::NonFinite: return QCoreApplication::translate("RunStatus", "non-finite");
    case RunStatus::StepUnderflow: return QCoreApplication::translate("RunStatus", "step-underflow");
    case RunStatus::MaxSteps: return QCoreApplication::translate("RunStatus", "max-steps");
    case RunStatus::NewtonFailure: return QCoreApplication::translate("RunStatus", "newton-failure");
    case RunStatus::SingularMatrix: return QCoreApplication::translate("RunStatus", "singular-matrix");
    case RunStatus::Cancelled: return QCoreApplication::translate("RunStatus", "cancelled");
    case RunStatus::InvalidInput: return QCoreApplication::translate("RunStatus", "invalid-input");
    }
    return QString::fromLatin1(runStatusName(status));
}

} // namespace fieldlab
