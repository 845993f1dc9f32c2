// import and export-ode: XPPAUT's .ode files to a scene and back (fieldlab/xpp_file.h).

#include "arguments.h"
#include "commands.h"

#include "fieldlab/output_file.h"
#include "fieldlab/scene_file.h"
#include "fieldlab/xpp_file.h"

#include <ostream>

namespace fieldlab::cli {

namespace {

/// Writes text to output (through a temporary renamed over it, never over an input), or to out
/// when no output was given.
int deliver(const std::string &command, const Arguments &args, const std::string &text, std::ostream &out,
            std::ostream &err)
{
    if (!args.has("output")) {
        out << text;
        return kExitOk;
    }
    const std::string output = args.value("output");
    if (auto problem = writeFileAtomically(output, text)) {
        err << "fieldlab-cli " << command << ": " << output << ": cannot write the file: " << *problem << "\n";
        return kExitFailure;
    }
    return kExitOk;
}

/// The words with -o spelled --output, the one short option (as render).
std::vector<std::string> withLongOutput(std::vector<std::string> words)
{
    for (std::string &w : words)
        if (w == "-o")
            w = "--output";
    return words;
}

/// The output checked before anything is read: not a folder or device, not the input.
void checkOutput(const Arguments &args)
{
    if (args.has("output"))
        if (auto problem = checkOutputFile(args.value("output"), {args.positional().front()}))
            throw UsageError("-o " + args.value("output") + ": " + *problem);
}

} // namespace

Scene loadSceneNoting(const std::string &file, std::ostream &err)
{
    std::vector<std::string> notes;
    Scene scene = loadSceneFile(file, {}, &notes);
    for (const std::string &note : notes)
        err << file << ": " << note << "\n";
    return scene;
}

int runImport(const std::vector<std::string> &argList, std::ostream &out, std::ostream &err)
{
    const std::vector<OptionSpec> specs = {
        {"output", "SCENE.json", "write the scene there (also -o; default: standard output)"},
        {"help", "", "this help"},
    };
    const Arguments args("import", specs, withLongOutput(argList));
    if (args.has("help")) {
        out << "usage: fieldlab-cli import FILE.ode [-o SCENE.json]\n\n"
               "Reads an XPPAUT .ode file into a scene with a typed field: x'=... and dx/dt=... equations,\n"
               "par, number, init, !derived parameters, user functions f(x,y)=..., fixed quantities, aux\n"
               "(the first becomes the scene's invariant), comments, \\ continuations, done, and the @ options\n"
               "total, t0, dt, nout, xlo, xhi, ylo, yhi, xp, yp, meth, maxstor, tol, atol, dtmin, dtmax.\n"
               "What a scene cannot hold (table, markov, wiener, global, delays, Volterra integrals, ran) is\n"
               "refused with its line; what is translated loosely is said on standard error, line by line.\n"
               "Exit status: 0 imported; 2 refused (the message names the line and what is wrong).\n\n"
            << optionsHelp(specs);
        return kExitOk;
    }
    if (args.positional().size() != 1)
        throw UsageError("import: expected one .ode file");
    checkOutput(args);
    const std::string &file = args.positional().front();
    XppImport imported;
    try {
        imported = loadXppFile(file);
    } catch (const XppError &e) {
        err << file << ": " << e.what() << "\n";
        return kExitUsage;
    }
    for (const std::string &note : imported.notes)
        err << file << ": " << note << "\n";
    return deliver("import", args, serializeScene(imported.scene), out, err);
}

int runExportOde(const std::vector<std::string> &argList, std::ostream &out, std::ostream &err)
{
    const std::vector<OptionSpec> specs = {
        {"output", "FILE.ode", "write the .ode file there (also -o; default: standard output)"},
        {"help", "", "this help"},
    };
    const Arguments args("export-ode", specs, withLongOutput(argList));
    if (args.has("help")) {
        out << "usage: fieldlab-cli export-ode SCENE [-o FILE.ode]\n\n"
               "Writes a scene as an XPPAUT .ode file: its equations, parameters, first seed, invariant (as aux)\n"
               "and first integrator (@ meth, dt, tol, atol, ...) in XPPAUT's words, the rest in one\n"
               "'# fieldlab-scene:' comment that XPPAUT skips and 'fieldlab-cli import' reads back: the round\n"
               "trip gives the scene exactly. Typed and preset fields only (a preset as its formulas); drawn\n"
               "and particle fields, and formulas XPPAUT cannot say (?:, rint, ...), are refused with the reason.\n"
               "Exit status: 0 written; 2 refused.\n\n"
            << optionsHelp(specs);
        return kExitOk;
    }
    if (args.positional().size() != 1)
        throw UsageError("export-ode: expected one scene file");
    checkOutput(args);
    const std::string &file = args.positional().front();
    std::string text;
    try {
        text = exportXpp(loadSceneNoting(file, err));
    } catch (const SceneError &e) {
        err << file << ": " << e.what() << "\n";
        return kExitUsage;
    } catch (const std::invalid_argument &e) {
        err << file << ": " << e.what() << "\n";
        return kExitUsage;
    }
    return deliver("export-ode", args, text, out, err);
}

} // namespace fieldlab::cli
