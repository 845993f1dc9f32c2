#pragma once
// The commands of fieldlab-cli. Each returns the process exit status: 0 ok, 2 bad input,
// 3 a run that stopped early (the status says why), 1 a failure of the machine: the output could
// not be written, or memory ran out.

#include <iosfwd>
#include <string>
#include <vector>

namespace fieldlab {
struct Scene;
}

namespace fieldlab::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;
constexpr int kExitStoppedEarly = 3;

int runSolve(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runCheck(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runMethods(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runPresets(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runRender(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runDemo(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runBench(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runAnalyze(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runImport(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);
int runExportOde(const std::vector<std::string> &args, std::ostream &out, std::ostream &err);

/// The scene of a file (loadSceneFile: a .ode file is imported), the import's notes on err one a
/// line ("vdp.ode: line 11: @ nplot: …"), so that no command drops them. Throws SceneError.
Scene loadSceneNoting(const std::string &file, std::ostream &err);

/// Dispatches argv[1] to its command; `--help`, unknown commands and usage errors are handled here.
int runCli(const std::vector<std::string> &argv, std::ostream &out, std::ostream &err);

} // namespace fieldlab::cli
