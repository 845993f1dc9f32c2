#include "widgets/runs_csv.h"

#include "widgets/compute_engine.h"

#include <QCoreApplication>
#include <QSaveFile>
#include <QTextStream>

namespace fieldlab {

namespace {

bool fail(const QString &fileName, const QSaveFile &file, QString *error)
{
    if (error != nullptr)
        *error = QCoreApplication::translate("fieldlab::RunsCsv", "%1: %2").arg(fileName, file.errorString());
    return false;
}

} // namespace

bool writeRunsCsv(const QString &fileName, const Scene &scene, const std::vector<std::string> &variables,
                  const ComputeEngine &engine, QString *error)
{
    QSaveFile file(fileName);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return fail(fileName, file, error);
    QTextStream out(&file);
    out << "integrator,method,seed,t";
    for (const std::string &name : variables)
        out << ',' << QString::fromStdString(name);
    out << '\n';
    for (const auto &[key, outcome] : engine.outcomes()) {
        const Trajectory &t = outcome->trajectory;
        for (std::size_t i = 0; i < t.size(); ++i) {
            out << key.first << ',' << QString::fromStdString(scene.integrators[key.first].solver.method) << ','
                << key.second << ',' << QString::number(t.times[i], 'g', 17);
            for (int c = 0; c < t.dimension; ++c)
                out << ',' << QString::number(t.states[i * std::size_t(t.dimension) + std::size_t(c)], 'g', 17);
            out << '\n';
        }
    }
    out.flush();
    if (!file.commit())
        return fail(fileName, file, error);
    return true;
}

} // namespace fieldlab
