#include "arguments.h"
#include "commands.h"
#include "terminal_text.h"

#include <new>
#include <ostream>

namespace fieldlab::cli {

namespace {

const char *kUsage =
    "usage: fieldlab-cli COMMAND [OPTIONS]\n\n"
    "FieldLab, headless: vector fields and ODE integrators.\n\n"
    "commands:\n"
    "  solve     integrate an initial value problem or a scene, print the samples (csv or json)\n"
    "  check     validate a scene file\n"
    "  methods   list the integration methods with their order and stability\n"
    "  presets   list the compiled fields\n"
    "  render    draw a scene to PNG, SVG or PDF, as the window shows it\n"
    "  demo      the course's first lessons, as tables\n"
    "  bench     work against precision: each method swept over h or the tolerance, errors and costs\n"
    "  analyze   the phase plane: equilibria, nullclines, closed orbits and their periods\n"
    "  import    read an XPPAUT .ode file into a scene\n"
    "  export-ode  write a scene as an XPPAUT .ode file\n\n"
    "'fieldlab-cli COMMAND --help' describes a command's options; 'fieldlab-cli --version' prints\n"
    "the version.\n";

} // namespace

namespace {

int dispatch(const std::string &command, const std::vector<std::string> &rest, std::ostream &out, std::ostream &err)
{
    try {
        if (command == "--help" || command == "-h" || command == "help") {
            out << kUsage;
            return kExitOk;
        }
        if (command == "--version") {
            out << "fieldlab-cli " FIELDLAB_VERSION "\n";
            return kExitOk;
        }
        if (command == "solve")
            return runSolve(rest, out, err);
        if (command == "check")
            return runCheck(rest, out, err);
        if (command == "methods")
            return runMethods(rest, out, err);
        if (command == "presets")
            return runPresets(rest, out, err);
        if (command == "render")
            return runRender(rest, out, err);
        if (command == "demo")
            return runDemo(rest, out, err);
        if (command == "bench")
            return runBench(rest, out, err);
        if (command == "analyze")
            return runAnalyze(rest, out, err);
        if (command == "import")
            return runImport(rest, out, err);
        if (command == "export-ode")
            return runExportOde(rest, out, err);
        err << "fieldlab-cli: unknown command '" << command << "'\n\n" << kUsage;
        return kExitUsage;
    } catch (const UsageError &e) {
        err << "fieldlab-cli " << command << ": " << e.what() << "\n";
        return kExitUsage;
    } catch (const std::bad_alloc &) {
        // The scene limits and the memory budget are meant to make this unreachable; if the
        // machine has less memory than they assume, it is still an answer, not an abort.
        err << "fieldlab-cli " << command << ": out of memory while running '" << command
            << "': the machine has less memory than this input needs\n";
        return kExitFailure;
    } catch (const std::exception &e) {
        // Nothing should reach here; if it does, it is still an answer, not a crash.
        err << "fieldlab-cli " << command << ": internal error: " << e.what() << "\n";
        return kExitFailure;
    }
}

} // namespace

int runCli(const std::vector<std::string> &argv, std::ostream &out, std::ostream &err)
{
    // Every byte printed passes through one filter (terminal_text.h): a scene's text never reaches
    // the terminal raw.
    PrintableStreambuf safeOutBuffer(out.rdbuf()), safeErrBuffer(err.rdbuf());
    std::ostream safeOut(&safeOutBuffer), safeErr(&safeErrBuffer);
    if (argv.size() < 2) {
        safeErr << kUsage;
        return kExitUsage;
    }
    const std::string &command = argv[1];
    const std::vector<std::string> rest(argv.begin() + 2, argv.end());
    int status = dispatch(command, rest, safeOut, safeErr);
    safeOutBuffer.finish();
    safeOut.flush();
    // A result that did not reach its reader is no result (a full disk, a closed stdout).
    if (safeOutBuffer.failed() || !out) {
        safeErr << "fieldlab-cli " << command << ": cannot write the output: "
                << describeWriteError(safeOutBuffer.writeError()) << "\n";
        status = kExitFailure;
    }
    safeErrBuffer.finish();
    safeErr.flush();
    return status;
}

} // namespace fieldlab::cli
