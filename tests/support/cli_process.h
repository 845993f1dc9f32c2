#pragma once
// Runs fieldlab-cli as a script would, for the CLI tests of every suite.

#include <QProcess>
#include <QStringList>

namespace fieldlab::testing {

struct CliOutcome {
    int exitCode = -1; ///< 128 for a crash (a signal): never an acceptable answer to any input
    QByteArray out, err;
};

/// Runs the CLI at `program` with args; a run past timeoutMs is killed and reported as timed out.
inline CliOutcome runCliProcess(const QString &program, const QStringList &args, int timeoutMs)
{
    QProcess process;
    process.start(program, args);
    CliOutcome o;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        o.err = "timed out";
        return o;
    }
    o.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : 128;
    o.out = process.readAllStandardOutput();
    o.err = process.readAllStandardError();
    return o;
}

} // namespace fieldlab::testing
