// Registration of the whirl subcommands. Every subcommand:
//  - takes its input file(s) as positional arguments and --json for a machine-readable summary on stdout;
//  - logs to stderr; throws whirl::InputError / whirl::Error on failure (main turns them into exit codes).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <filesystem>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "whirl/inputs/model_file.hpp"
#include "whirl/io.hpp"

namespace whirl::app {

// The helpers the commands share live in options.cpp (this header declares them), the flutter analyses in their
// commands' files (cmd_flutter.cpp, cmd_map.cpp, cmd_macx.cpp), the airframe export in cmd_modes.cpp.

// Print a JSON summary on stdout (pretty, stable key order as inserted).
void printJson(const nlohmann::ordered_json& j);

// The flight-speed options, one meaning in every command: --v A,B,... (m/s), --v-range A:B:N (N speeds from
// A to B m/s, as in `whirl flutter`) and --vd-range FROM:TO:STEP (multiples of the propeller's V_D).
struct SpeedOptions {
    std::vector<double> v;
    std::string v_range, vd_range;
};
void addSpeedOptions(CLI::App* c, SpeedOptions& o);
// Whirl's data folder `what` ("models" or "scripts"): $WHIRL_DATA_DIR/what, the installed share/whirl/what next
// to the executable's bin/, or the source tree of a build-tree executable. Throws whirl::Error naming where it looked.
std::string dataDir(const std::string& what);
std::filesystem::path executableDir();  // folder of the running executable (/proc/self/exe)
// "did you mean ..." for a mistyped subcommand or long option after a command-line error ("" when none).
std::string suggestionFor(const CLI::App& app, int argc, char** argv);
// "A:B:N" -> N speeds from A to B (m/s); 0 <= A < B, N >= 2. Throws whirl::InputError naming `opt`.
std::vector<double> parseRange(const std::string& s, const std::string& opt);
// The speeds of exactly one of the three options, all > 0 (optionally increasing) and plausible for a propeller
// of tip speed `tip_speed` (advance ratio J = pi V / (Omega R) <= kMaxAdvanceRatio), so that a range given in
// the other option's units is an error, not a silent "no flutter point". Throws whirl::InputError.
constexpr double kMaxAdvanceRatio = 10.0;
std::vector<double> parseSpeeds(const SpeedOptions& o, double v_dive, double tip_speed, bool increasing);

// --force: an output file or folder that Whirl did not write may be replaced (never an input of the run; io.hpp
// OutputRules). One description for every command.
CLI::Option* addForceOption(CLI::App* c, bool& force);
// The rules of a run's outputs on a modal model file: its inputs are the file, its propellers' files (propeller or
// TM file), its NASTRAN structure files and its Q(k) cache.
whirl::OutputRules modelFileRules(const flutter::ModalModelFile& m, bool force);

// Flutter analysis of a modal model file (`whirl flutter`): V-g-f CSV per mode, vgf.h5 and flutter.json in
// outdir; returns the JSON. speeds empty: the file's flutter section. method "" = the file's, "g" or "pk".
// force: outdir may be a folder Whirl did not write (modelFileRules).
nlohmann::ordered_json analyseFlutter(const std::string& file, const std::string& method, const std::vector<double>& speeds,
                                      const std::string& outdir, bool force = false);
// The convergence policy (README "Convergence"): when the result's critical speed is not trustworthy
// (out["convergence"]["critical_ok"] false) and neither `accept` nor the file's flutter.accept_unconverged is
// set, logs why and throws QuietExit{3} (the outputs are already written and marked).
void exitOnUntrustedCriticalSpeed(const nlohmann::ordered_json& out, const std::string& file, bool accept);
// Throws whirl::Error naming `input` and the JSON path of the first NaN or infinite number in j (results are
// checked before they are written: a non-finite value is never written as a JSON null).
void requireFinite(const nlohmann::ordered_json& j, const std::string& input, const std::string& path = "");

// The modes of a model file at one airspeed V > 0 (roots and eigenvectors, no flutter-point search); method "" =
// the file's own. `opt` names the option or key V came from in errors.
struct ModesAt {
    std::string file;
    whirl::flutter::ModalModelFile model;
    whirl::flutter::FlutterResult result;
};
ModesAt solveModesAt(const std::string& file, double V, const std::string& method, const std::string& opt);
// MACX between mode m of a and mode m of b (solved at the same airspeed), for each m of `modes` (1-based structural
// mode numbers; the branch that starts from that mode). Solve the reference side once for several comparisons.
std::vector<double> macxOfModes(const ModesAt& a, const ModesAt& b, const std::vector<int>& modes);

// A `kind: airframe` file's modal model exported into dir as `whirl modes FILE --out DIR` does; returns the
// path of its modal.yaml, or "" when `file` is not an airframe file.
std::string exportAirframeStructure(const std::string& file, const std::string& dir);

// Stability map (`whirl map`): map.csv, boundary.csv, map.json in outdir; returns the JSON.
nlohmann::ordered_json analyseMap(const std::string& file, double V, const std::string& grid, const std::string& method,
                                  const std::string& outdir, bool force = false);


// Each cmd_<command>.cpp provides one of these (cmd_study.cpp: the study commands); main.cpp calls them all, in
// this order (the order of `whirl --help`).
void registerModesCommand(CLI::App& app);     // modes
void registerDescribeCommand(CLI::App& app);  // describe
void registerSchemaCommand(CLI::App& app);    // schema
void registerTrimCommand(CLI::App& app);      // trim
void registerSimulateCommand(CLI::App& app);  // simulate
void registerHrCommand(CLI::App& app);        // hr
void registerFlutterCommand(CLI::App& app);   // flutter
void registerMacxCommand(CLI::App& app);      // macx
void registerMapCommand(CLI::App& app);       // map
void registerIdentifyCommand(CLI::App& app);  // identify
void registerTmCommand(CLI::App& app);        // tm
void registerStudyCommands(CLI::App& app);    // sweep, run
void registerValidateCommand(CLI::App& app);  // validate
void registerAeroCommand(CLI::App& app);      // aero

}  // namespace whirl::app
