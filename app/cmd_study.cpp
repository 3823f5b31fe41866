// Study subcommands: `sweep` (the TM sets of a study file, parallel and resumable; issue 4) and `run` (the
// whole study: TM sets, mass removal, flutter analyses, stability maps, plots and report.md; issue 6).
//
// `whirl run` output folder:
//   tm/<case>.h5, tm/<case>_nomass.h5      TM sets (as identified; propeller mass removed), tm/points/...
//   models/<analysis>.yaml                 the generated modal model (structure file + this propeller model)
//   inputs/                                copies of the files the generated models refer to
//   flutter/<analysis>/{flutter.json, vgf.h5, vgf_mode_NN.csv}
//   maps/<analysis>_V<v>/{map.json, map.csv, boundary.csv}
//   plots/*.png                            (scripts/plot_tm.py, plot_vgf.py, plot_map.py; matplotlib Agg)
//   flutter_speeds.csv, summary.json, report.md
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <optional>
#include <thread>
#include <tuple>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "commands.hpp"
#include "mpi.hpp"
#include "study.hpp"
#include "whirl/airframe/export.hpp"
#include "whirl/checksum.hpp"
#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/identify/sweep.hpp"
#include "whirl/identify/tm_ops.hpp"
#include "whirl/io.hpp"
#include "whirl/propeller/model_file.hpp"
#include "whirl/yaml_text.hpp"
#include "whirl/tm/file.hpp"

namespace whirl::app {
namespace {
using nlohmann::ordered_json;
namespace fs = std::filesystem;

ordered_json numOrNull(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); }

void logProgress(const identify::SweepProgress& p) {
    spdlog::info("[{}/{}] {} identified in {:.2f} s{}; elapsed {:.0f} s, ETA {:.0f} s", p.done, p.total, p.what, p.seconds,
                 mpi::size() > 1 ? fmt::format(" (rank {})", p.rank) : "", p.elapsed_s, p.eta_s);
}

// --shard I/N (1-based); I or N left out (`--shard /N`, `--shard slurm`): from the Slurm job array
std::pair<int, int> parseShard(const std::string& text) {
    const std::string rule = "expected I/N with 1 <= I <= N (shards are numbered from 1; a Slurm array is submitted as "
                             "--array=1-N, see the README 'Large sweeps')";
    std::string a, b;
    if (text != "slurm") {
        const auto slash = text.find('/');
        if (slash == std::string::npos) throw InputError("command line", 0, "--shard", rule, text);
        a = text.substr(0, slash);
        b = text.substr(slash + 1);
    }
    auto fromEnv = [&](const char* var, const char* what) {
        const char* v = std::getenv(var);
        if (!v || !*v)
            throw InputError("command line", 0, "--shard",
                             fmt::format("{} is not given and {} is not set (not a task of a Slurm job array); give --shard I/N",
                                         what, var),
                             text);
        return std::string(v);
    };
    if (a.empty()) a = fromEnv("SLURM_ARRAY_TASK_ID", "the shard I");
    if (b.empty()) b = fromEnv("SLURM_ARRAY_TASK_COUNT", "the number of shards N");
    auto toInt = [&](const std::string& x) {
        std::size_t used = 0;
        int v = 0;
        try {
            v = std::stoi(x, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != x.size() || x.empty()) throw InputError("command line", 0, "--shard", rule, a + "/" + b);
        return v;
    };
    const int i = toInt(a), n = toInt(b);
    if (n < 1 || i < 1 || i > n) throw InputError("command line", 0, "--shard", rule, a + "/" + b);
    return {i, n};
}

// The inputs of a study's run (none of its outputs may replace one): the study, structure and propeller files.
OutputRules studyRules(const Study& st, bool force) { return OutputRules{{st.file, st.structure_file, st.propeller_file}, force}; }

// Whether `dir` holds a sweep of an older Whirl (written before the folder marker): its manifest or shard records.
bool olderSweep(const std::string& dir) {
    try {
        if (fs::exists(dir + "/manifest.json") &&
            ordered_json::parse(schema::readTextFile(dir + "/manifest.json")).value("format", "") == "whirl-sweep-manifest")
            return true;
    } catch (const std::exception&) {
        return false;
    }
    return fs::is_directory(dir + "/shards");
}

// The study's TM sets into `dir`: the whole sweep, or shard I of N; under MPI shared by the ranks. Ranks > 0
// get nothing back (rank 0 writes and reports everything). The folder is claimed first (claimOutputFolder: a
// folder of other files is refused unless force).
std::optional<identify::SweepResult> sweepStudy(const Study& st, const std::string& dir_in, int jobs, bool quick, bool force,
                                                int shard = 0, int shards = 0) {
    const std::string dir = normalOutputPath(dir_in);
    identify::SweepOptions o;
    o.out_dir = dir;
    o.jobs = jobs;
    o.progress = logProgress;
    o.shard = shard;
    o.shards = shards;
    const auto configs = studyConfigs(st, quick);
    if (mpi::size() > 1 && mpi::rank() != 0) {
        const identify::SweepPlan plan(configs, dir);  // the validation of rank 0
        const int code = mpi::awaitStart();
        if (code != 0) throw QuietExit{code};
        mpi::work(plan, jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
        return std::nullopt;
    }
    std::size_t points = 0;
    for (const auto& c : configs) points += c.v.size();
    spdlog::info("{}: {} TM sets, {} points (speed x case){}{}{}", st.file, configs.size(), points, quick ? ", quick variant" : "",
                 shards ? fmt::format(", shard {}/{}", shard, shards) : "", mpi::size() > 1 ? fmt::format(", {} MPI ranks", mpi::size()) : "");
    if (mpi::size() == 1) {
        claimOutputFolder(dir, "whirl sweep", "--out", studyRules(st, force), olderSweep);
        return identify::sweep(configs, o);
    }
    o.distribute = mpi::distributor();
    o.ranks = mpi::size();
    try {
        claimOutputFolder(dir, "whirl sweep", "--out", studyRules(st, force), olderSweep);
        return identify::sweep(configs, o);
    } catch (const InputError&) {
        if (!mpi::announced()) mpi::announce(2);
        throw;
    } catch (...) {
        if (!mpi::announced()) mpi::announce(1);
        throw;
    }
}

// ---- whirl sweep ----
struct SweepArgs {
    std::string file, out, shard, merge;
    int jobs = 0;
    bool quick = false, json = false, force = false;
};

void printSweepJson(const identify::SweepResult& res, ordered_json j) {
    ordered_json cases = ordered_json::array();
    for (const auto& x : res.cases) {
        ordered_json c = {{"name", x.name}};
        if (!x.tm_file.empty()) c["tm_file"] = x.tm_file;
        c["computed"] = x.computed;
        c["reused"] = x.reused;
        cases.push_back(c);
    }
    j["cases"] = cases;
    j["points"] = res.points;
    j["computed"] = res.computed;
    j["reused"] = res.reused;
    j["ranks"] = res.computed_per_rank.size();
    j["computed_per_rank"] = res.computed_per_rank;
    j["points_computed"] = res.computed;  // the names of earlier versions
    j["points_reused"] = res.reused;
    printJson(j);
}

void runSweepCommand(const SweepArgs& a) {
    if (!a.merge.empty()) {
        if (!a.shard.empty())
            throw InputError("command line", 0, "--merge", "joins the finished shards of a folder; it cannot be combined with --shard");
        if (!a.file.empty() || !a.out.empty())
            throw InputError("command line", 0, "--merge", "takes the folder only: whirl sweep --merge DIR (no STUDY, no --out)");
        if (mpi::rank() != 0) return;
        const auto res = identify::mergeSweep(a.merge);
        if (!a.json) {
            for (const auto& r : res.cases) std::cout << fmt::format("{}: {} (merged)\n", r.name, r.tm_file);
            return;
        }
        printSweepJson(res, {{"out", a.merge}, {"merged", true}, {"manifest", a.merge + "/manifest.json"}});
        return;
    }
    if (a.file.empty()) throw InputError("command line", 0, "STUDY", "give a study file (whirl sweep STUDY --out DIR) or --merge DIR");
    if (a.out.empty()) throw InputError("command line", 0, "--out", "the output folder is required: whirl sweep STUDY --out DIR");
    int shard = 0, shards = 0;
    if (!a.shard.empty()) std::tie(shard, shards) = parseShard(a.shard);
    const Study st = loadStudy(a.file);
    const auto res = sweepStudy(st, a.out, a.jobs, a.quick, a.force, shard, shards);
    if (!res) return;  // a rank > 0
    if (!a.json) {
        for (const auto& r : res->cases)
            std::cout << (shards ? fmt::format("{}: shard {}/{} ({} computed, {} reused)\n", r.name, shard, shards, r.computed, r.reused)
                                 : fmt::format("{}: {} ({} computed, {} reused)\n", r.name, r.tm_file, r.computed, r.reused));
        return;
    }
    ordered_json j;
    j["study"] = a.file;
    j["out"] = a.out;
    if (shards) {
        j["shard"] = fmt::format("{}/{}", shard, shards);
        j["shard_record"] = fmt::format("{}/shards/shard-{}-of-{}.json", a.out, shard, shards);
    } else {
        j["manifest"] = a.out + "/manifest.json";
    }
    printSweepJson(*res, j);
}

// ---- whirl run ----
std::string pythonExe() { return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

// Run a plot script; returns "" on success, else the reason (the script's message is in the log).
std::string plot(const std::string& script, const std::vector<std::string>& args, const std::string& log) {
    auto quoted = [](const std::string& a) {  // one shell word: single quotes, a ' inside as '\''
        std::string q = "'";
        for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    };
    std::string cmd = pythonExe() + " " + quoted(dataDir("scripts") + "/" + script);
    for (const auto& a : args) cmd += " " + quoted(a);
    cmd += " >>" + quoted(log) + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc == 0) return "";
    const int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    return code == 2 ? "a Python package is missing (see " + log + ")" : fmt::format("{} failed (exit {}, see {})", script, code, log);
}

// `target` as a path relative to the folder of the file `from` (generated files refer to their inputs
// relatively, so an output folder can be moved with the inputs it copied).
std::string relativeTo(const std::string& target, const std::string& from) {
    const fs::path base = fs::absolute(fs::path(from)).parent_path();
    return fs::absolute(fs::path(target)).lexically_normal().lexically_relative(base.lexically_normal()).string();
}

// Copy of an input file into DIR/inputs/ (same name; a different file of that name is kept apart by a hash
// suffix); returns its path.
std::string copyInput(const std::string& file, const std::string& dir) {
    const std::string text = schema::readTextFile(file);
    fs::create_directories(dir + "/inputs");
    fs::path dst = fs::path(dir) / "inputs" / fs::path(file).filename();
    if (fs::exists(dst) && schema::readTextFile(dst.string()) != text)
        dst = fs::path(dir) / "inputs" / (fs::path(file).stem().string() + "-" + hashText(text).substr(0, 8) + fs::path(file).extension().string());
    if (!fs::exists(dst)) writeFileAtomic(dst.string(), text);
    return dst.string();
}

// The structure file with the flutter section of the study and its propeller attachments set up for one analysis;
// the files it refers to (propeller files, hub modes, TM files) are copied into DIR/inputs/ and every path is
// relative to the generated file, so the output folder can be moved. For a TM analysis every attachment whose
// propeller_file is the study's propeller gets the analysis' TM set (identical propellers share it; each keeps
// its own hub_modes / node_axes, so the TM is turned onto its own axes, and its own rotation: one turning
// against the study's propeller takes the mirrored TM, mirror: true). Attachments of other propellers keep
// their own model; the generated file's header says which.
// mask: the TM attachments' mask (thesis §4.1.4); slipstream false: the airframe aerodynamics' slipstream factors
// (aero.slipstreams) are removed from this analysis.
void writeModel(const Study& st, const std::string& path, const std::string& tm_file, double rho, const std::vector<double>& speeds,
                const std::string& dir, const std::string& mask = "none", bool slipstream = false) {
    YAML::Node n = schema::loadYamlFile(st.structure_file);
    YAML::Node props = n["propellers"];
    if (!props || !props.IsSequence() || props.size() < 1)
        throw InputError(st.structure_file, 0, "propellers", "the structure file of a study needs a propeller attachment");
    auto resolved = [&](const YAML::Node& v) { return schema::resolvePath(st.structure_file, v.as<std::string>()); };
    const std::string study_prop = fs::weakly_canonical(st.propeller_file).string();
    const std::string study_rotation = whirl::toString(propeller::loadPropeller(st.propeller_file).rotation);
    std::vector<std::string> with_tm, own;
    for (std::size_t i = 0; i < props.size(); ++i) {
        YAML::Node a = props[i];
        const std::string name = a["name"] ? a["name"].as<std::string>() : fmt::format("propellers[{}]", i);
        auto input = [&](const std::string& key) {  // a path of the structure file, as seen from the generated file
            a[key] = relativeTo(copyInput(resolved(a[key]), dir), path);
        };
        const bool study_propeller = a["propeller_file"] && fs::weakly_canonical(resolved(a["propeller_file"])).string() == study_prop;
        if (!tm_file.empty() && study_propeller) {
            const bool opposite = a["rotation"] && a["rotation"].as<std::string>() != study_rotation;
            for (const char* k : {"propeller_file", "theodorsen_lag", "lift_lag", "rotor_inertia", "derivatives", "transform", "tm_file", "mirror"})
                a.remove(k);
            a["model"] = "tm";
            a["tm_file"] = relativeTo(tm_file, path);
            if (opposite) a["mirror"] = true;
            a["tm_low_speed"] = "quadratic";  // thesis §3.1.3: below the first TM speed, its TM scaled by (V / V_min)^2
            if (st.steady_loads != "none") a["steady_loads"] = st.steady_loads;  // docs/steady-loads.md
            if (mask != "none") a["mask"] = mask;
            with_tm.push_back(name + (opposite ? " (mirrored)" : "") + (mask != "none" ? ", " + mask : ""));
        } else {
            for (const char* k : {"propeller_file", "tm_file"})
                if (a[k]) input(k);
            if (!tm_file.empty()) own.push_back(name);
        }
        for (const char* k : {"hub_modes_file"})
            if (a[k]) input(k);
    }
    if (!tm_file.empty() && with_tm.empty())
        throw InputError(st.structure_file, 0, "propellers",
                         fmt::format("no attachment names the study's propeller file {} (propeller_file): the TM sets would attach nowhere",
                                     st.propeller_file));
    // the structure's own files (CSV/HDF5 matrices, NASTRAN op4/punch/bdf): referred to where they are (an exported
    // airframe's are inside the run folder)
    if (YAML::Node sn = n["structure"]; sn && sn.IsMap())
        for (const char* k : {"mass_file", "stiffness_file", "damping_file", "op4", "punch", "bdf"})
            if (sn[k]) {
                std::string v = sn[k].as<std::string>(), dataset;
                if (const auto h = v.find(".h5:"); h != std::string::npos) {
                    dataset = v.substr(h + 3);
                    v = v.substr(0, h + 3);
                }
                sn[k] = relativeTo(resolved(YAML::Node(v)), path) + dataset;
            }
    std::string aero_note;
    YAML::Node aero = n["aero"];
    if (slipstream && !(aero && aero.IsMap()))
        throw InputError(st.file, st.slipstreams_line, "slipstream",
                         fmt::format("needs airframe aerodynamics (the key aero of the structure {})", st.structure_file));
    if (aero && aero.IsMap()) {
        for (const char* k : {"grids_file", "grid_modes_file"})
            if (aero[k]) aero[k] = relativeTo(copyInput(resolved(aero[k]), dir), path);
        if (slipstream) {
            if (!st.slipstreams_yaml.empty()) aero["slipstreams"] = YAML::Load(st.slipstreams_yaml);
            if (!aero["slipstreams"])
                throw InputError(st.file, 0, "flutter.slipstreams",
                                 fmt::format("an analysis has slipstream: true, but neither the study nor the structure {} "
                                             "(aero.slipstreams) gives the slipstreams",
                                             st.structure_file));
            aero_note = "; airframe slipstream factors w_kk on";
        } else if (aero["slipstreams"]) {
            aero.remove("slipstreams");
            aero_note = "; the structure file's airframe slipstream factors removed";
        }
        // one Q(k) cache per slipstream state, shared by the analyses (the DLM's default is one per model file)
        if (aero["kind"] && aero["kind"].as<std::string>() == "dlm" && !(aero["cache"] && aero["cache"].as<std::string>() == "none"))
            aero["cache"] = slipstream && aero["slipstreams"] ? "airframe-slipstream.dlm-cache.h5" : "airframe.dlm-cache.h5";
    }
    YAML::Node f = n["flutter"] ? n["flutter"] : YAML::Node(YAML::NodeType::Map);
    f["rho"] = rho;
    f["v_min"] = speeds.front();
    f["v_max"] = speeds.back();
    f["n_speeds"] = static_cast<int>(speeds.size());
    f["method"] = st.method;
    n["flutter"] = f;
    YAML::Emitter e;
    e << n;
    const std::string what = tm_file.empty() ? std::string("the structure file's own")
                                             : fmt::format("{} on {}{}", relativeTo(tm_file, path), fmt::join(with_tm, ", "),
                                                           own.empty() ? "" : fmt::format("; own models: {}", fmt::join(own, ", ")));
    writeFileAtomic(path, fmt::format("# generated by whirl run from {} (study {}); propeller models: {}{}; paths relative to "
                                      "this file\n{}\n",
                                      st.structure_file, st.file, what, aero_note, e.c_str()));
}

struct Analysis {
    std::string name, label, model;
    std::string mask = "none";
    bool slipstream = false;
    std::vector<ThesisMode> thesis_modes;
    std::vector<double> macx_hr;   // MACX against the HR analysis at V_D per flutter.modes entry (empty: not computed)
    double v_f = NAN, f_f = NAN;   // first onset (lowest speed)
    std::string mode;
    std::optional<double> thesis;
    ordered_json json;
    bool below = false;            // the first onset is "at or below" the first speed (unstable from the start)
    bool divergence = false;       // the first onset is a static divergence (f = 0)
    bool extrapolated = false;     // the first onset rests on a TM extrapolated beyond its table
    bool converged = true;         // every root and flutter point of the analysis converged
    bool critical_ok = true;       // the convergence policy: the critical speed is trustworthy (README "Convergence")
};

// The lowest onset of one structural mode (1-based; 0: of any mode) of an analysis
struct ModeOnset {
    double v_f = NAN, f_f = NAN;
    bool below = false, divergence = false, extrapolated = false;
    std::string name, whirl;
};

ModeOnset modeOnset(const Analysis& a, int mode) {
    ModeOnset o;
    if (mode > 0)
        for (const auto& m : a.json["modes"])
            if (m["mode"].get<int>() == mode) o.name = m["name"].get<std::string>();
    for (const auto& fp : a.json["flutter_points"]) {
        if (!fp["onset"].get<bool>() || (mode > 0 && fp["mode"].get<int>() != mode)) continue;
        const double v = fp["v_m_s"].get<double>();
        if (std::isfinite(o.v_f) && v >= o.v_f) continue;
        o.v_f = v;
        o.f_f = fp["f_hz"].get<double>();
        o.below = fp["below_range"].get<bool>();
        o.divergence = fp["divergence"].get<bool>();
        o.extrapolated = fp["extrapolated"].get<bool>();
        o.whirl = fp.contains("whirl") ? fp["whirl"].get<std::string>() : "";
        if (mode == 0) o.name = fp["name"].get<std::string>();
    }
    return o;
}

void firstOnset(Analysis& a) {
    const ModeOnset o = modeOnset(a, 0);
    a.v_f = o.v_f;
    a.f_f = o.f_f;
    a.mode = o.name + (o.whirl.empty() ? "" : " (" + o.whirl + ")");
    a.below = o.below;
    a.divergence = o.divergence;
    a.extrapolated = o.extrapolated;
    a.converged = a.json["converged"].get<bool>();
    a.critical_ok = a.json["convergence"]["critical_ok"].get<bool>();
}

// V_F as the report shows it: "<= V" when unstable from the first speed, marked when not converged
std::string vfText(const Analysis& a) {
    if (!std::isfinite(a.v_f)) return a.critical_ok ? "stable" : "stable (NOT CONVERGED)";
    return fmt::format("{}{:.2f}{}{}{}", a.below ? "<= " : "", a.v_f, a.divergence ? " (divergence)" : "",
                       a.extrapolated ? " (extrapolated TM)" : "", a.critical_ok ? "" : " (NOT CONVERGED)");
}

// Aircraft studies (the structure is an airframe stick model, exported with its airframe_geometry.json): per analysis
// the V-g-f of its elastic modes, the modes with a flutter point in colour and a close-up at each crossing
// (scripts/plot_vgf.py --closeups), and a sketch of each flutter onset's mode shape (scripts/plot_modeshape.py).
// Writes plots/vgf_<analysis>.png and plots/shape_<analysis>_<k>.png (k: the point's place in flutter.json) and
// returns the report's section.
std::string airframeFlutterPlots(const std::vector<Analysis>& an, const std::string& dir, const std::string& geometry,
                                 const std::string& log) {
    const ordered_json g = ordered_json::parse(schema::readTextFile(geometry));
    const int n_rigid = g["n_rigid"].get<int>(), n_all = static_cast<int>(g["modes"].size());
    std::ostringstream r;
    r << "## Flutter modes of the airframe (V-g-f in the form of thesis Figs. 5.3/5.4)\n\n"
      << fmt::format("Mode numbers are those of the flutter output (`flutter/<analysis>/flutter.json`): mode j is the airframe's "
                     "mode j + {0} (mode 1 is named \"mode{1}\"); the airframe's modes 1-{0} are rigid-body modes, not in the "
                     "modal model. The V-g-f plots show its elastic modes {1}-{2} (flutter modes 1-{3}): the modes with a "
                     "flutter point thick and coloured, the others thin grey, a close-up around each crossing (V_F, 0) and "
                     "(V_F, f_F). The sketches show the motion u = Phi q of the flutter eigenvector at the stick model's "
                     "nodes (`structure/airframe_geometry.json`, basic frame of the airframe file, m) at the phase of "
                     "largest amplitude (solid) and 90 deg later (dashed), in top, front and side view, scaled for "
                     "display; the squares are the propeller hubs.\n\n",
                     n_rigid, n_rigid + 1, n_all, n_all - n_rigid);
    for (const auto& a : an) {
        const std::string d = dir + "/flutter/" + a.name;
        const std::string vgf = "plots/vgf_" + a.name + ".png";
        const std::string why = plot("plot_vgf.py", {d + "/flutter.json", "--out", dir + "/" + vgf, "--closeups", "--title",
                                                     fmt::format("{} (models/{}.yaml): V-g-f of the airframe's elastic modes {}-{} "
                                                                 "(flutter modes 1-{}), {}, frame P, SI",
                                                                 a.label, a.name, n_rigid + 1, n_all, n_all - n_rigid,
                                                                 a.json.value("method", std::string()))},
                                     log);
        if (!why.empty()) spdlog::warn("plot of {}: {}", a.name, why);
        const auto& fps = a.json["flutter_points"];
        if (fps.empty()) continue;
        r << "### " << a.label << "\n\n" << (why.empty() ? fmt::format("![V-g-f {}]({})\n\n", a.label, vgf) : "V-g-f: " + why + "\n\n");
        for (std::size_t k = 0; k < fps.size(); ++k) {
            const auto& fp = fps[k];
            if (!fp["onset"].get<bool>() || fp["divergence"].get<bool>()) continue;
            const std::string png = fmt::format("plots/shape_{}_{}.png", a.name, k + 1);
            const std::string w = plot("plot_modeshape.py", {d + "/flutter.json", "--geometry", geometry, "--point",
                                                             std::to_string(k + 1), "--out", dir + "/" + png},
                                       log);
            if (!w.empty()) spdlog::warn("mode sketch of {} point {}: {}", a.name, k + 1, w);
            r << fmt::format("* mode {} ({}), V_F = {:.2f} m/s, f_F = {:.3f} Hz{}: ", fp["mode"].get<int>(), fp["name"].get<std::string>(),
                             fp["v_m_s"].get<double>(), fp["f_hz"].get<double>(),
                             fp.value("whirl", std::string()).empty() ? "" : ", " + fp["whirl"].get<std::string>())
              << (w.empty() ? fmt::format("![mode sketch]({})", png) : "no sketch: " + w) << "\n";
        }
        r << "\n";
    }
    return r.str();
}

std::string fmtV(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : "stable"; }
std::string fmtVU(double v) { return std::isfinite(v) ? fmt::format("{:.2f} m/s", v) : "stable"; }

// The report's table of case pairs that differ only in the blade strips' aerodynamics (quasi-steady, Jones-Wagner
// lift lag), with the thesis' value beside when the study gives one, and which strip model comes nearer it.
// V_F "stable" counts as the top speed of the range (a bound: the distance to the thesis is then at least that).
std::string liftLagSection(const std::vector<std::pair<const StudyCase*, const StudyCase*>>& pairs,
                           const std::function<const Analysis*(const std::string&)>& find, double v_top) {
    const bool thesis = std::any_of(pairs.begin(), pairs.end(), [](auto& p) { return p.first->thesis_v || p.second->thesis_v; });
    auto bounded = [&](double v) { return std::isfinite(v) ? v : v_top; };
    auto distance = [&](double v, double vt) { return std::abs(std::log(bounded(v) / bounded(vt))); };
    std::string t = "## Strip aerodynamics: quasi-steady vs Jones-Wagner lift lag\n\nEach row: two TM sets that differ only "
                    "in the blade strips' aerodynamics, quasi-steady (lift in phase with the angle of attack) or with the lift "
                    "lag of Wagner's indicial function in Jones' two-state approximation per strip (README \"The "
                    "multibody propeller\").\n\n";
    t += thesis ? "| blades | quasi-steady V_F (m/s) | Wagner lag V_F (m/s) | Wagner / quasi-steady | thesis V_F (m/s) | nearer the thesis |\n"
                  "|---|---|---|---|---|---|\n"
                : "| blades | quasi-steady V_F (m/s) | Wagner lag V_F (m/s) | Wagner / quasi-steady |\n|---|---|---|---|\n";
    int n = 0, nq = 0, nw = 0;
    std::string between;
    for (const auto& [qc, wc] : pairs) {
        const Analysis *q = find(qc->name), *w = find(wc->name);
        const std::string ratio = std::isfinite(q->v_f) && std::isfinite(w->v_f) ? fmt::format("{:.3f}", w->v_f / q->v_f) : "-";
        t += fmt::format("| {} | {} | {} | {}", qc->label, vfText(*q), vfText(*w), ratio);
        if (thesis) {
            const std::optional<double> th = qc->thesis_v ? qc->thesis_v : wc->thesis_v;
            if (!th) {
                t += " | - | - |\n";
                continue;
            }
            const double dq = distance(q->v_f, *th), dw = distance(w->v_f, *th);
            ++n;
            std::string nearer = "equal";
            if (dq + 1e-12 < dw) nearer = "quasi-steady", ++nq;
            else if (dw + 1e-12 < dq) nearer = "Wagner lag", ++nw;
            t += fmt::format(" | {} | {} |\n", fmtV(*th), nearer);
            if (std::isfinite(q->v_f) && std::isfinite(w->v_f) && std::isfinite(*th) &&
                (*th - q->v_f) * (*th - w->v_f) < 0)
                between += fmt::format("{}{} ({:.0f} % of the way from the quasi-steady to the Wagner-lag V_F)",
                                       between.empty() ? "" : ", ", qc->label, 100 * (*th - q->v_f) / (w->v_f - q->v_f));
        } else {
            t += " |\n";
        }
    }
    t += fmt::format("\n\"stable\": no onset up to {:.1f} m/s (counted as that speed when compared with the thesis).\n\n", v_top);
    if (thesis && n > 0) {
        t += fmt::format("Nearer the thesis: the quasi-steady strips in {} of {} rows, the Wagner-lag strips in {}{}. ", nq, n, nw,
                         n - nq - nw > 0 ? fmt::format(", equal in {}", n - nq - nw) : "");
        if (!between.empty())
            t += "The thesis' value lies between the two strip models for " + between +
                 ": this fits a thesis strip model (\"unsteady strip theory\", §3.1.1, the model not named) with less lift lag "
                 "than Wagner's function, or a thesis blade that differs from ours (the thesis gives no planform). ";
        t += "The lag delays the blade lift behind the angle of attack of the whirl motion; the rows above show by how much "
             "that changes V_F for each blade.\n\n";
    }
    return t;
}

struct RunOptions {
    std::string file, out;
    int jobs = 0;
    bool quick = false, json = false, plots = true, force = false;
};

void runStudy(const RunOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    Study st = loadStudy(o.file);
    if (st.structure_file.empty()) throw InputError(o.file, 0, "structure_file", "whirl run needs a structure file");
    const std::string dir = normalOutputPath(o.out.empty() ? "run-" + st.name + (o.quick ? "-quick" : "") : o.out);
    const std::string log = dir + "/plots/plot.log";
    const std::string structure_source = st.structure_file;
    std::string geometry;  // airframe_geometry.json of an airframe structure (empty: none)
    if (mpi::rank() == 0) {
        // the folder of an older Whirl's run (before the marker): its TM sweep
        claimOutputFolder(dir, "whirl run", "--out", studyRules(st, o.force), [](const std::string& d) { return olderSweep(d + "/tm"); });
        fs::create_directories(dir + "/plots");
        std::ofstream(log, std::ios::trunc).close();
        // an airframe stick model: its modal model (the file the analyses are generated from) first
        const std::string modal = exportAirframeStructure(st.structure_file, dir + "/structure");
        if (!modal.empty()) {
            st.structure_file = modal;
            geometry = dir + "/structure/" + airframe::kExportGeometryFile;
        }
    }
    spdlog::info("whirl run {} -> {}{}", o.file, dir, o.quick ? " (quick)" : "");

    // 1. TM sets (cached, resumable)
    const auto swept = sweepStudy(st, dir + "/tm", o.jobs, o.quick, o.force);
    if (!swept) return;  // a rank > 0 of an MPI job: rank 0 does the rest
    const auto& sweep = swept->cases;
    const auto configs = studyConfigs(st, o.quick);
    // 2. propeller mass removed (Eq. 4.2-4.3)
    std::vector<tm::TransferMatrixSet> tms;
    for (const auto& r : sweep) {
        tm::TransferMatrixSet t = tm::readTmFile(r.tm_file);
        tms.push_back(t);
        identify::removePropellerMass(t, r.tm_file, false);
        tm::writeTmFile(dir + "/tm/" + r.name + "_nomass.h5", t);
    }
    // 3. flutter
    const propeller::PropellerDefinition prop = propeller::loadPropeller(st.propeller_file);
    const double rho = configs.front().set.sim.rho;
    std::vector<double> speeds;
    {
        const YAML::Node n = schema::loadYamlFile(st.structure_file);
        double a = st.v_min, b = st.v_max;
        int ns = o.quick ? st.quick_n_speeds : st.n_speeds;
        if (!(a > 0)) a = n["flutter"] && n["flutter"]["v_min"] ? n["flutter"]["v_min"].as<double>() : 0.2 * prop.operating.v_dive;
        if (!(b > 0)) b = n["flutter"] && n["flutter"]["v_max"] ? n["flutter"]["v_max"].as<double>() : 1.4 * prop.operating.v_dive;
        if (ns < 2) ns = n["flutter"] && n["flutter"]["n_speeds"] ? n["flutter"]["n_speeds"].as<int>() : 121;
        for (int i = 0; i < ns; ++i) speeds.push_back(a + (b - a) * i / (ns - 1));
    }
    std::vector<Analysis> an;
    if (st.hr) {
        Analysis a;
        a.name = "hr";
        a.label = "HR (Houbolt-Reed)";
        a.thesis = st.thesis_hr;
        a.thesis_modes = st.thesis_hr_modes;
        a.slipstream = st.hr_slipstream;
        an.push_back(a);
    }
    for (const auto& c : st.cases) {
        if (o.quick && !c.quick) continue;
        const bool swept_here = std::any_of(sweep.begin(), sweep.end(), [&](const auto& r) { return r.name == c.tmName(); });
        if (!swept_here) continue;  // not part of --quick
        Analysis a;
        a.name = c.name;
        a.label = c.label;
        a.model = dir + "/tm/" + c.tmName() + "_nomass.h5";
        a.thesis = c.thesis_v;
        a.thesis_modes = c.thesis_modes;
        a.mask = c.mask;
        a.slipstream = c.slipstream;
        an.push_back(a);
    }
    const Analysis* hr_an = nullptr;
    std::optional<ModesAt> hr_modes;  // HR's modes at V_D, solved once for the MACX of every TM analysis
    auto hrModesAtVd = [&]() -> const ModesAt& {
        if (!hr_modes) hr_modes = solveModesAt(hr_an->model, prop.operating.v_dive, st.method, "V_D");
        return *hr_modes;
    };
    for (auto& a : an) {
        const std::string d = dir + "/flutter/" + a.name;
        fs::create_directories(dir + "/models");
        const std::string tmf = a.model;
        a.model = dir + "/models/" + a.name + ".yaml";
        writeModel(st, a.model, tmf, rho, speeds, dir, a.mask, a.slipstream);
        if (a.name == "hr") hr_an = &a;
        else if (hr_an && !st.modes.empty())  // the thesis' MACX of each tabulated mode against HR at V_D (Table 5.1)
            a.macx_hr = macxOfModes(hrModesAtVd(), solveModesAt(a.model, prop.operating.v_dive, st.method, "V_D"), st.modes);
        a.json = analyseFlutter(a.model, st.method, {}, d);
        firstOnset(a);
        spdlog::info("flutter {}: V_F = {}{}", a.name, vfText(a), std::isfinite(a.v_f) ? fmt::format(" m/s, {:.3f} Hz ({})", a.f_f, a.mode) : "");
        if (o.plots && geometry.empty()) {  // an airframe's: airframeFlutterPlots
            const std::string why = plot("plot_vgf.py", {d + "/flutter.json", "--out", dir + "/plots/vgf_" + a.name + ".png"}, log);
            if (!why.empty()) spdlog::warn("plot of {}: {}", a.name, why);
        }
    }
    // 4. maps
    ordered_json maps = ordered_json::array();
    const std::string grid = o.quick ? st.quick_map_grid : st.map_grid;
    for (const auto& m : st.maps) {
        if (o.quick && !m.quick) continue;
        const Analysis* a = nullptr;
        for (const auto& x : an)
            if (x.name == m.name) a = &x;
        if (!a) continue;  // a case left out of --quick
        for (double V : m.v) {
            const std::string name = fmt::format("{}_V{:.1f}", m.name, V), d = dir + "/maps/" + name;
            fs::create_directories(d);
            const ordered_json mj = analyseMap(a->model, V, grid, st.method, d);
            maps.push_back({{"analysis", m.name}, {"v_m_s", V}, {"dir", d}, {"n_unstable", mj["n_unstable"]},
                            {"n_points", mj["x"]["values"].size() * mj["y"]["values"].size()}, {"n_boundary", mj["boundary"].size()},
                            {"converged", mj["converged"]}, {"n_not_converged", mj["n_not_converged"]}});
            if (o.plots) {
                const std::string why = plot("plot_map.py", {d + "/map.json", "--out", dir + "/plots/map_" + name + ".png"}, log);
                if (!why.empty()) spdlog::warn("plot of map {}: {}", name, why);
            }
        }
    }
    // 5. TM plots (thesis Fig. 3.4): the identified sets with the mass removed, at V_D
    std::vector<std::string> tm_plots;
    if (o.plots && !sweep.empty()) {
        std::vector<std::string> args;
        for (std::size_t i = 0; i < sweep.size() && i < 4; ++i) args.push_back(dir + "/tm/" + sweep[i].name + "_nomass.h5");
        double vbest = tms.front().V.front();
        for (double v : tms.front().V)
            if (std::abs(v - prop.operating.v_dive) < std::abs(vbest - prop.operating.v_dive)) vbest = v;
        args.insert(args.end(), {"--v", fmt::format("{:.10g}", vbest), "--out", dir + "/plots/tm_entries.png", "--title",
                                 fmt::format("TM entries (propeller mass removed) at V = {:.1f} m/s", vbest)});
        const std::string why = plot("plot_tm.py", args, log);
        if (!why.empty()) spdlog::warn("TM plot: {}", why);
        else tm_plots.push_back("plots/tm_entries.png");
    }

    const std::string airframe_section = o.plots && !geometry.empty() ? airframeFlutterPlots(an, dir, geometry, log) : "";

    // 6. tables, summary, report
    std::string csv = fmt::format("# whirl {} run of {} (hash {}); V_F: lowest onset of the g-method ({} speeds {:g}..{:g} m/s)\n",
                                  whirl::version(), st.file, st.hash, speeds.size(), speeds.front(), speeds.back());
    csv += "analysis,label,v_f,f_f,mode,below_range,divergence,converged,thesis_v_f\n-,-,m/s,Hz,-,-,-,-,m/s\n";
    ordered_json fsj, rows = ordered_json::array();
    for (const auto& a : an) {
        csv += fmt::format("{},\"{}\",{},{},{},{},{},{},{}\n", a.name, a.label, std::isfinite(a.v_f) ? fmt::format("{:.6g}", a.v_f) : "",
                           std::isfinite(a.f_f) ? fmt::format("{:.6g}", a.f_f) : "", a.mode, a.below ? 1 : 0, a.divergence ? 1 : 0,
                           a.converged ? 1 : 0,
                           a.thesis ? (std::isfinite(*a.thesis) ? fmt::format("{:.6g}", *a.thesis) : "stable") : "");
        fsj[a.name] = numOrNull(a.v_f);
        rows.push_back({{"analysis", a.name}, {"label", a.label}, {"v_f_m_s", numOrNull(a.v_f)}, {"f_f_hz", numOrNull(a.f_f)},
                        {"mode", a.mode}, {"below_range", a.below}, {"divergence", a.divergence}, {"converged", a.converged},
                        {"warnings", a.json["warnings"]},
                        {"thesis_v_f_m_s", a.thesis ? numOrNull(*a.thesis) : ordered_json(nullptr)},
                        {"dir", dir + "/flutter/" + a.name}});
        if (!a.mask.empty() && a.name != "hr") rows.back()["mask"] = a.mask;
        rows.back()["slipstream"] = a.slipstream;
        if (!st.modes.empty()) {
            ordered_json mj = ordered_json::array();
            for (std::size_t k = 0; k < st.modes.size(); ++k) {
                const ModeOnset mo = modeOnset(a, st.modes[k]);
                ordered_json t = nullptr;
                for (const auto& x : a.thesis_modes)
                    if (x.mode == st.modes[k]) t = std::isfinite(x.v) ? ordered_json(x.v) : ordered_json("stable");
                mj.push_back({{"mode", st.modes[k]}, {"name", mo.name}, {"v_f_m_s", numOrNull(mo.v_f)}, {"f_f_hz", numOrNull(mo.f_f)},
                              {"below_range", mo.below}, {"whirl", mo.whirl},
                              {"macx_hr_at_v_d", k < a.macx_hr.size() ? ordered_json(a.macx_hr[k]) : ordered_json(nullptr)},
                              {"thesis_v_f_m_s", t}});
            }
            rows.back()["modes"] = mj;
        }
    }
    writeFileAtomic(dir + "/flutter_speeds.csv", csv);
    ordered_json quality = ordered_json::array();
    for (std::size_t i = 0; i < tms.size(); ++i) {
        auto mx = [](const std::vector<double>& v) {
            double m = NAN;
            for (double x : v)
                if (std::isfinite(x)) m = std::isfinite(m) ? std::max(m, x) : x;
            return m;
        };
        // the TM method: the linear method records itself among the TM set's operations (identify/tm_set.cpp)
        const bool linear = std::any_of(tms[i].operations.begin(), tms[i].operations.end(),
                                        [](const std::string& op) { return op.rfind("linear method", 0) == 0; });
        quality.push_back({{"case", sweep[i].name}, {"method", linear ? "linear" : "pulse"},
                           {"linearity_max", numOrNull(mx(tms[i].quality_linearity))},
                           {"end_residual_max", numOrNull(mx(tms[i].quality_end_residual))},
                           {"low_frequency_error_max", numOrNull(mx(tms[i].quality_low_frequency_error))},
                           {"linear_deviation_max", numOrNull(mx(tms[i].quality_linear_deviation))},
                           {"computed", sweep[i].computed}, {"reused", sweep[i].reused}});
        // the isolated blade at each trim (modal blades): speeds where it is unstable on its own
        ordered_json unstable = ordered_json::array();
        const auto& br = tms[i].trim_blade_max_real;
        for (std::size_t a = 0; a < br.size() && a < tms[i].V.size(); ++a)
            if (std::isfinite(br[a]) && br[a] > 0)
                unstable.push_back({{"v_m_s", tms[i].V[a]},
                                    {"max_real_1_s", br[a]},
                                    {"freq_hz", a < tms[i].trim_blade_freq.size() ? numOrNull(tms[i].trim_blade_freq[a]) : ordered_json(nullptr)}});
        quality.back()["blade_alone_computed"] = !br.empty() && std::any_of(br.begin(), br.end(), [](double x) { return std::isfinite(x); });
        quality.back()["blade_alone_unstable"] = unstable;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ordered_json sum;
    sum["study"] = o.file;
    sum["study_hash"] = st.hash;
    sum["whirl_version"] = whirl::version();
    sum["quick"] = o.quick;
    sum["out"] = dir;
    sum["flutter_speeds"] = fsj;
    sum["analyses"] = rows;
    sum["maps"] = maps;
    sum["tm_quality"] = quality;
    sum["units"] = {{"v", "m/s"}, {"f", "Hz"}};
    sum["elapsed_s"] = elapsed;
    writeFileAtomic(dir + "/summary.json", sum.dump(2) + "\n");

    // report.md: numbers and a discussion generated from them
    auto find = [&](const std::string& n) -> const Analysis* {
        for (const auto& a : an)
            if (a.name == n) return &a;
        return nullptr;
    };
    std::ostringstream r;
    r << "# Whirl study report: " << st.name << (o.quick ? " (quick variant)" : "") << "\n\n";
    r << fmt::format("Study `{}` (hash {}), propeller `{}`, structure `{}`, Whirl {}. Trim {}; {} TM speeds per case; flutter by "
                     "the {} over {} speeds {:.1f}..{:.1f} m/s, rho {:g} kg/m^3. All numbers below are generated from the "
                     "outputs in this folder ({:.0f} s).\n\n",
                     st.file, st.hash, st.propeller_file,
                     structure_source == st.structure_file ? structure_source
                                                           : fmt::format("{}` (modal model exported to `{}", structure_source, st.structure_file),
                     whirl::version(), configs.front().trim,
                     configs.front().v.size(), st.method == "g" ? "g-method" : "p-k method", speeds.size(), speeds.front(),
                     speeds.back(), rho, elapsed);
    if (o.quick)
        r << "**Quick variant: coarse TM speed and flutter grids, to check a set-up only. These numbers are not for use; run "
             "without --quick for results.**\n\n";
    if (!st.description.empty()) r << st.description << "\n\n";
    const bool thesis_study = st.thesis_hr || !st.thesis_hr_modes.empty() ||
                              std::any_of(an.begin(), an.end(), [](const Analysis& a) { return a.thesis || !a.thesis_modes.empty(); });
    r << (thesis_study ? "## Flutter speeds (thesis Table 3.4 form)\n\n" : "## Flutter speeds\n\n");
    r << "| analysis | V_F (m/s) | V_F / V_D | f_F (Hz) | mode | thesis V_F (m/s) | ours / thesis |\n|---|---|---|---|---|---|---|\n";
    const double vd = prop.operating.v_dive;
    for (const auto& a : an) {
        std::string th = "-", ratio = "-";
        if (a.thesis) {
            th = fmtV(*a.thesis);
            if (std::isfinite(*a.thesis) && std::isfinite(a.v_f)) ratio = fmt::format("{:.3f}", a.v_f / *a.thesis);
            else if (!std::isfinite(*a.thesis) && !std::isfinite(a.v_f)) ratio = "both stable";
        }
        r << fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", a.label, vfText(a),
                         std::isfinite(a.v_f) ? fmt::format("{:.3f}", a.v_f / vd) : "-",
                         std::isfinite(a.f_f) ? fmt::format("{:.3f}", a.f_f) : "-", a.mode.empty() ? "-" : a.mode, th, ratio);
    }
    r << fmt::format("\n\"stable\": no onset of flutter up to {:.1f} m/s; \"<= V\": unstable already at the first speed V (the onset "
                     "lies at or below it). Tables: `flutter_speeds.csv`, `summary.json`; V-g-f per analysis in "
                     "`flutter/<analysis>/`.\n\n",
                     speeds.back());
    if (thesis_study) {  // which rows agree with the thesis within 5 % (both stable: agree; one stable: differ)
        std::vector<std::string> agree, differ;
        for (const auto& a : an) {
            if (!a.thesis) continue;
            const bool ts = !std::isfinite(*a.thesis), os = !std::isfinite(a.v_f);
            if (ts && os) agree.push_back(a.label + " (both stable)");
            else if (ts || os) differ.push_back(fmt::format("{} ({} vs thesis {})", a.label, fmtV(a.v_f), fmtV(*a.thesis)));
            else if (std::abs(a.v_f / *a.thesis - 1) <= 0.05) agree.push_back(fmt::format("{} ({:+.1f} %)", a.label, 100 * (a.v_f / *a.thesis - 1)));
            else differ.push_back(fmt::format("{} ({:+.1f} %)", a.label, 100 * (a.v_f / *a.thesis - 1)));
        }
        if (!agree.empty() || !differ.empty())
            r << fmt::format("Within 5 % of the thesis: {}. Not within 5 %: {}. The discussion below takes up the differences.\n\n",
                             agree.empty() ? "none" : fmt::format("{}", fmt::join(agree, "; ")),
                             differ.empty() ? "none" : fmt::format("{}", fmt::join(differ, "; ")));
    }
    if (!st.modes.empty()) {
        r << "## Flutter speed per mode" << (thesis_study ? " (thesis Tables 5.1 and 5.2 form)" : "") << "\n\n"
          << "| analysis | mode | V_F (m/s) | f_F (Hz) | whirl | MACX vs HR at V_D | thesis V_F (m/s) | ours / thesis |\n"
             "|---|---|---|---|---|---|---|---|\n";
        for (const auto& a : an)
            for (std::size_t k = 0; k < st.modes.size(); ++k) {
                const ModeOnset mo = modeOnset(a, st.modes[k]);
                std::string th = "-", ratio = "-";
                for (const auto& t : a.thesis_modes)
                    if (t.mode == st.modes[k]) {
                        th = std::isfinite(t.v) ? fmt::format("{:.2f}", t.v) : "stable";
                        if (std::isfinite(t.v) && std::isfinite(mo.v_f)) ratio = fmt::format("{:.3f}", mo.v_f / t.v);
                        else if (!std::isfinite(t.v) && !std::isfinite(mo.v_f)) ratio = "both stable";
                    }
                r << fmt::format("| {} | {} {} | {} | {} | {} | {} | {} | {} |\n", a.label, st.modes[k], mo.name,
                                 std::isfinite(mo.v_f) ? fmt::format("{}{:.2f}", mo.below ? "<= " : "", mo.v_f) : "stable",
                                 std::isfinite(mo.f_f) ? fmt::format("{:.3f}", mo.f_f) : "-", mo.whirl.empty() ? "-" : mo.whirl,
                                 k < a.macx_hr.size() ? fmt::format("{:.4f}", a.macx_hr[k]) : "-", th, ratio);
            }
        r << fmt::format("\nV_F of a mode: its lowest onset of flutter; MACX (Vacher et al. 2010) of the mode's eigenvector "
                         "against the HR analysis' at V_D = {:.1f} m/s (1: the same shape).\n\n",
                         prop.operating.v_dive);
    }
    {
        std::string conv;
        for (const auto& a : an) {
            const auto& msgs = a.json["warning_messages"];
            if (a.converged && msgs.empty()) continue;
            conv += fmt::format("* **{}**: {}{} warning(s)\n", a.label, a.converged ? "" : "NOT CONVERGED; ", msgs.size());
            for (std::size_t k = 0; k < msgs.size() && k < 5; ++k) conv += fmt::format("  * {}\n", msgs[k].get<std::string>());
            if (msgs.size() > 5) conv += fmt::format("  * ... {} more in `flutter/{}/flutter.json`\n", msgs.size() - 5, a.name);
        }
        for (const auto& m : maps)
            if (!m["converged"].get<bool>())
                conv += fmt::format("* **map {} at {:.1f} m/s**: NOT CONVERGED at {} grid or boundary points (`{}/map.json`)\n",
                                    m["analysis"].get<std::string>(), m["v_m_s"].get<double>(), m["n_not_converged"].get<int>(),
                                    m["dir"].get<std::string>());
        r << "## Convergence\n\n"
          << (conv.empty() ? std::string("Every root at every speed, every flutter point and every map point converged (no "
                                         "warnings).\n\n")
                           : "Results marked NOT CONVERGED are not to be used before the cause is removed.\n\n" + conv + "\n");
    }
    r << "## Discussion\n\n";
    const Analysis* hr = find("hr");
    if (hr && st.thesis_hr && std::isfinite(hr->v_f))
        r << fmt::format("* **Calibration.** The HR flutter speed of the reference propeller is {:.2f} m/s, {:+.1f} % from the "
                         "thesis' {:.2f} m/s (required: within 3 %). The thesis gives no blade geometry; the planform of "
                         "`models/propeller.yaml` was checked against the HR speed by a one-at-a-time sensitivity study "
                         "(`docs/calibration.md`, `scripts/hr_sensitivity.py`): root cut-out and taper move it by a few per cent, "
                         "a uniform chord scale barely, twist and C_D,min not at all (HR has no drag or steady lift).\n",
                         hr->v_f, 100 * (hr->v_f / *st.thesis_hr - 1), *st.thesis_hr);
    const Analysis* rig = find("tm_rigid");
    if (hr && rig) {
        if (std::isfinite(hr->v_f) && std::isfinite(rig->v_f))
            r << fmt::format("* **TM rigid vs HR.** The rigid-blade TM gives {:.2f} m/s, {:+.1f} % against HR{}. The TM linearises "
                             "the strip loads about the trimmed operating point including drag and steady lift, and uses "
                             "quasi-steady strips (no lift deficiency) unless unsteady lift is switched on; HR takes Theodorsen's "
                             "lift deficiency as the structure file's `lift_lag` says (README \"Houbolt-Reed\") and omits the "
                             "steady loading by construction (thesis Eq. 2.16-2.19), so the two differ by physics, not error.\n",
                             rig->v_f, 100 * (rig->v_f / hr->v_f - 1),
                             hr->thesis && rig->thesis && std::isfinite(*hr->thesis) && std::isfinite(*rig->thesis)
                                 ? fmt::format(" (thesis: TM rigid {:.2f} vs HR {:.2f}, {:+.1f} %)", *rig->thesis, *hr->thesis,
                                               100 * (*rig->thesis / *hr->thesis - 1))
                                 : std::string());
        else
            r << fmt::format("* **TM rigid vs HR.** HR: {}, TM rigid: {}.\n", fmtVU(hr->v_f), fmtVU(rig->v_f));
    }
    // elastic trend over k_scale (cases with m_scale 1 and modal blades, the strip model of the rigid reference)
    const bool base_lag = [&] {
        for (const auto& c : st.cases)
            if (c.name == "tm_rigid") return c.config.set.sim.unsteady_lift;
        return st.cases.empty() ? false : st.cases.front().config.set.sim.unsteady_lift;
    }();
    std::vector<std::pair<double, const Analysis*>> trend;
    std::map<std::pair<double, double>, const Analysis*> km;
    for (const auto& c : st.cases) {
        const Analysis* a = find(c.name);
        // one analysis per blade variant of the study's trim: no shared TM sets (masks, slipstream), no other trims
        if (!a || c.config.set.sim.blades != sim::BladeModel::Modal || !c.tm_of.empty() || c.slipstream ||
            c.config.trim != configs.front().trim || c.config.set.sim.unsteady_lift != base_lag)
            continue;
        km[{c.config.prop.blade.k_scale, c.config.prop.blade.m_scale}] = a;
        if (c.config.prop.blade.m_scale == 1.0 && c.config.prop.aero.cd_min == prop.aero.cd_min) trend.push_back({c.config.prop.blade.k_scale, a});
    }
    if (!trend.empty()) {
        std::sort(trend.begin(), trend.end(), [](auto& x, auto& y) { return x.first > y.first; });
        r << "* **Blade elasticity (k_scale, m_scale 1).** ";
        for (std::size_t i = 0; i < trend.size(); ++i)
            r << fmt::format("{}k = {:g}: {}", i ? "; " : "", trend[i].first, fmtVU(trend[i].second->v_f));
        std::string th;
        for (auto& t : trend)
            if (t.second->thesis)
                th += fmt::format("{}k {:g}: {}", th.empty() ? "" : ", ", t.first,
                                  std::isfinite(*t.second->thesis) ? fmt::format("{:.2f}", *t.second->thesis) : "stable");
        r << (th.empty() ? std::string(". ") : ". Thesis: " + th + " m/s. ");
        if (rig && std::isfinite(rig->v_f)) {
            int above = 0, n = 0;
            for (auto& t : trend)
                if (t.first >= 1.0) {
                    ++n;
                    above += !std::isfinite(t.second->v_f) || t.second->v_f > rig->v_f;
                }
            if (n) r << fmt::format("Of the {} cases with k >= 1, {} flutter above the rigid-blade TM (or not at all): blade elasticity "
                                    "{}{}. ", n, above, above == n ? "is stabilising" : "is not uniformly stabilising",
                                    thesis_study ? (above == n ? ", as in the thesis" : ", unlike the thesis") : "");
        }
        // the softest blade against the next stiffer one (trend sorted stiffest first)
        if (trend.size() >= 2) {
            const auto& soft = trend.back();
            const auto& next = trend[trend.size() - 2];
            if (std::isfinite(soft.second->v_f) && (!std::isfinite(next.second->v_f) || soft.second->v_f < next.second->v_f))
                r << fmt::format("The softest blade (k {:g}) flutters below the next stiffer one (k {:g}): very soft blades "
                                 "destabilise again. ",
                                 soft.first, next.first);
        }
        r << "\n";
    }
    {
        auto at = [&](double k, double m) -> const Analysis* {
            auto it = km.find({k, m});
            return it == km.end() ? nullptr : it->second;
        };
        const Analysis *k2m1 = at(2, 1), *k2m2 = at(2, 2), *k1m1 = at(1, 1), *k1m05 = at(1, 0.5);
        if (thesis_study && k2m1 && k2m2 && k1m1 && k1m05)
            r << fmt::format("* **Mass vs stiffness (thesis §3.3.2).** k 2 / m 1: {}; k 2 / m 2: {}; k 1 / m 1: {}; k 1 / m 0.5: {}. "
                             "Doubling the mass at constant stiffness halves the blade's frequency squared like halving the "
                             "stiffness, yet the thesis found that the stiffness, not the mass, drives the stabilisation; compare "
                             "k 2 / m 2 with k 1 / m 1 (same frequencies) above.\n",
                             fmtVU(k2m1->v_f), fmtVU(k2m2->v_f), fmtVU(k1m1->v_f), fmtVU(k1m05->v_f));
    }
    for (const auto& c : st.cases)
        if (c.config.prop.aero.cd_min != prop.aero.cd_min)
            for (const auto& b : st.cases)
                if (b.config.prop.aero.cd_min == prop.aero.cd_min && b.config.set.sim.blades == c.config.set.sim.blades &&
                    b.config.set.sim.unsteady_lift == c.config.set.sim.unsteady_lift && b.config.trim == c.config.trim &&
                    b.config.prop.blade.k_scale == c.config.prop.blade.k_scale && b.config.prop.blade.m_scale == c.config.prop.blade.m_scale) {
                    const Analysis *x = find(c.name), *y = find(b.name);
                    if (x && y)
                        r << fmt::format("* **C_D,min sensitivity.** {} with C_D,min = {:g}: {}; with the propeller file's {:g}: {}. "
                                         "The profile drag enters the TM through the trim and the linearised drag terms; HR "
                                         "ignores it.\n",
                                         c.label, c.config.prop.aero.cd_min, fmtVU(x->v_f), prop.aero.cd_min, fmtVU(y->v_f));
                }
    // quasi-steady vs Jones-Wagner strips: the pairs of cases that differ only in the strip model
    std::string lag_section;
    {
        std::vector<std::pair<const StudyCase*, const StudyCase*>> pairs;  // (quasi-steady, Wagner)
        for (const auto& c : st.cases)
            if (c.config.set.sim.unsteady_lift && find(c.name))
                for (const auto& b : st.cases)
                    if (!b.config.set.sim.unsteady_lift && find(b.name) && b.config.set.sim.blades == c.config.set.sim.blades &&
                        b.config.trim == c.config.trim && b.config.prop.aero.cd_min == c.config.prop.aero.cd_min &&
                        b.config.prop.blade.k_scale == c.config.prop.blade.k_scale &&
                        b.config.prop.blade.m_scale == c.config.prop.blade.m_scale && b.mask == c.mask &&
                        b.slipstream == c.slipstream && b.tm_of.empty() && c.tm_of.empty()) {
                        pairs.push_back({&b, &c});
                        break;
                    }
        if (!pairs.empty()) lag_section = liftLagSection(pairs, find, speeds.back());
        if (pairs.size() == 1)
            r << fmt::format("* **Lift deficiency.** {} (Jones-Wagner lift lag per strip): {}; quasi-steady strips ({}): {} "
                             "(the structure file's HR propeller takes its lag from its key lift_lag, README "
                             "\"Houbolt-Reed\").\n",
                             pairs[0].second->label, fmtVU(find(pairs[0].second->name)->v_f), pairs[0].first->label,
                             fmtVU(find(pairs[0].first->name)->v_f));
        else if (pairs.size() > 1)
            r << fmt::format("* **Lift deficiency.** {} blade variants with quasi-steady and with Jones-Wagner strips: the table "
                             "\"Strip aerodynamics\" below (the structure file's HR propeller takes its lag from its key "
                             "lift_lag, README \"Houbolt-Reed\").\n",
                             pairs.size());
    }
    {  // the same blade variant at other trims (own TM sets, same mask, no slipstream factor): what the thrust changes
        std::map<std::tuple<int, double, double, double, bool, std::string>, std::vector<const StudyCase*>> byBlade;
        for (const auto& c : st.cases) {
            if (!find(c.name) || !c.tm_of.empty() || c.slipstream) continue;
            const auto& cf = c.config;
            byBlade[{static_cast<int>(cf.set.sim.blades), cf.prop.blade.k_scale, cf.prop.blade.m_scale, cf.prop.aero.cd_min,
                     cf.set.sim.unsteady_lift, c.mask}]
                .push_back(&c);
        }
        for (const auto& [key, list] : byBlade) {
            std::set<std::string> trims;
            for (const StudyCase* c : list) trims.insert(c->config.trim);
            if (trims.size() < 2 || list.size() != trims.size()) continue;
            const Analysis* base = nullptr;
            for (const StudyCase* c : list)
                if (c->config.trim == "windmill") base = find(c->name);
            r << "* **Trims.** ";
            for (std::size_t i = 0; i < list.size(); ++i) {
                const Analysis* a = find(list[i]->name);
                r << fmt::format("{}{} ({}): {}", i ? "; " : "", list[i]->label, list[i]->config.trim, fmtVU(a->v_f));
                if (base && a != base && std::isfinite(a->v_f) && std::isfinite(base->v_f))
                    r << fmt::format(" ({:+.1f} % against windmilling)", 100 * (a->v_f / base->v_f - 1));
            }
            r << (st.steady_loads == "none" ? ". The TM analyses leave out the steady-load term of the thrust and shaft torque "
                                              "(flutter.steady_loads none, docs/steady-loads.md).\n"
                                            : ".\n");
        }
    }
    {  // analyses of one TM set that differ in the mask or the slipstream factors: what each changes
        std::map<std::string, std::vector<const StudyCase*>> byTm;
        for (const auto& c : st.cases)
            if (find(c.name)) byTm[c.tmName()].push_back(&c);
        auto perModes = [&](const Analysis& a) {
            std::string t;
            for (int m : st.modes) t += fmt::format("{}{}", t.empty() ? "" : " / ", fmtV(modeOnset(a, m).v_f));
            return st.modes.empty() ? fmtVU(a.v_f) : t + " m/s";
        };
        for (const auto& [tmn, list] : byTm) {
            std::vector<std::pair<double, const StudyCase*>> masks;
            for (const StudyCase* c : list)
                if (!c->slipstream) masks.push_back({find(c->name)->v_f, c});
            if (masks.size() >= 2) {
                std::stable_sort(masks.begin(), masks.end(), [](auto& x, auto& y) {
                    return (std::isfinite(x.first) ? x.first : 1e300) < (std::isfinite(y.first) ? y.first : 1e300);
                });
                r << fmt::format("* **Masks (TM set {}).** ", tmn);
                for (std::size_t i = 0; i < masks.size(); ++i)
                    r << fmt::format("{}{} ({}): {}", i ? "; " : "", masks[i].second->label, masks[i].second->mask,
                                     perModes(*find(masks[i].second->name)));
                r << fmt::format(" (modes {}). Lowest first flutter speed: {}.\n", fmt::join(st.modes, " / "), masks.front().second->label);
            }
            for (const StudyCase* c : list) {
                if (!c->slipstream) continue;
                for (const StudyCase* b : list)
                    if (!b->slipstream && b->mask == c->mask) {
                        const Analysis *x = find(c->name), *y = find(b->name);
                        r << fmt::format("* **Slipstream factor.** {}: {} with w_kk, {} without", c->label, perModes(*x), perModes(*y));
                        if (std::isfinite(x->v_f) && std::isfinite(y->v_f))
                            r << fmt::format(" (first onset {:+.2f} %)", 100 * (x->v_f / y->v_f - 1));
                        r << ".\n";
                        break;
                    }
            }
        }
    }
    {  // maps at a common speed, ordered by their unstable area (thesis Fig. 3.7)
        std::map<double, std::vector<std::pair<std::size_t, std::string>>> byV;
        for (const auto& m : maps) {
            const Analysis* a = find(m["analysis"].get<std::string>());
            byV[m["v_m_s"].get<double>()].push_back({m["n_unstable"].get<std::size_t>(), a ? a->label : m["analysis"].get<std::string>()});
        }
        for (auto& [V, list] : byV) {
            if (list.size() < 2) continue;
            std::stable_sort(list.begin(), list.end());
            r << fmt::format("* **Stability maps at {:.1f} m/s** (unstable grid points, smallest first): ", V);
            for (std::size_t i = 0; i < list.size(); ++i) r << fmt::format("{}{} {}", i ? ", " : "", list[i].second, list[i].first);
            r << (thesis_study ? ". Thesis Fig. 3.7 at V_D: nominal < m 0.5 < k 2 / m 2 < k 2 (stiffness, more than mass or "
                                 "frequency, sets the unstable area).\n"
                               : ".\n");
        }
    }
    r << "\n" << lag_section;
    r << "## Identification quality\n\n| TM set | method | points computed / reused | max linearity | max end residual | max low-frequency error | max deviation from the linear method |\n|---|---|---|---|---|---|---|\n";
    for (const auto& q : quality) {
        auto f = [&](const char* k) { return q[k].is_null() ? std::string("-") : fmt::format("{:.2e}", q[k].get<double>()); };
        r << fmt::format("| {} | {} | {} / {} | {} | {} | {} | {} |\n", q["case"].get<std::string>(), q["method"].get<std::string>(), q["computed"].get<std::size_t>(),
                         q["reused"].get<std::size_t>(), f("linearity_max"), f("end_residual_max"), f("low_frequency_error_max"), f("linear_deviation_max"));
    }
    r << "\nMethod: pulse (pulse runs and FFT, the thesis' method) or linear (the model linearised about the trim, its transfer "
         "function in the frequency domain: no pulse, so no linearity check and no end residual; README \"Linear TMs\"). "
         "Linearity: relative H change of a half-amplitude theta pulse; end residual: response left in the last pulse width "
         "relative to its peak; low-frequency error: zero-frequency bin against the quasi-static tilt stiffness (rigid blades); "
         "deviation from the linear method (`simulation.cross_check`): the pulse TM's largest distance from the linear TM of "
         "the same point, relative to each column's largest entry (~3e-4 expected).\n\n";
    {  // blade-alone instability: a finding of its own, not whirl
        r << "## Blade-alone stability\n\nThe isolated blade (hub held, quasi-steady strips) linearised at each trim, from the "
             "modal or chain blade's own eigenvalues (README \"Blade-alone stability\"): a positive real part is an instability of the "
             "blade itself, independent of whirl; the TM of such a point is not the transfer function of a stable system and its "
             "pulse response does not decay.\n\n| TM set | speeds with the blade alone unstable |\n|---|---|\n";
        for (const auto& q : quality) {
            std::string s;
            if (!q["blade_alone_computed"].get<bool>()) s = "not computed (rigid blades, or a TM file without it)";
            else if (q["blade_alone_unstable"].empty()) s = "none (stable at every trim)";
            else
                for (const auto& u : q["blade_alone_unstable"])
                    s += fmt::format("{}{:.1f} m/s ({}Hz, +{:.3g} 1/s)", s.empty() ? "" : ", ", u["v_m_s"].get<double>(),
                                     u["freq_hz"].is_null() ? std::string("? ") : fmt::format("{:.1f} ", u["freq_hz"].get<double>()),
                                     u["max_real_1_s"].get<double>());
            r << fmt::format("| {} | {} |\n", q["case"].get<std::string>(), s);
        }
        r << "\n";
    }
    if (!maps.empty()) {
        r << "## Stability maps\n\n| analysis | V (m/s) | unstable grid points | boundary points | plot |\n|---|---|---|---|---|\n";
        for (const auto& m : maps) {
            const std::string name = fmt::format("{}_V{:.1f}", m["analysis"].get<std::string>(), m["v_m_s"].get<double>());
            r << fmt::format("| {} | {:.1f} | {} of {}{} | {} | {} |\n", m["analysis"].get<std::string>(), m["v_m_s"].get<double>(),
                             m["n_unstable"].get<std::size_t>(), m["n_points"].get<std::size_t>(),
                             m["converged"].get<bool>() ? "" : fmt::format(" (NOT CONVERGED at {})", m["n_not_converged"].get<int>()),
                             m["n_boundary"].get<std::size_t>(),
                             o.plots ? fmt::format("![map](plots/map_{}.png)", name) : "-");
        }
        r << fmt::format("\nGrid: `{}` (structure file parameters).\n\n", grid);
    }
    r << airframe_section;
    if (o.plots) {
        r << "## Plots\n\n";
        for (const auto& p : tm_plots) r << "![TM entries](" << p << ")\n\n";
        for (const auto& a : an)
            if (airframe_section.empty() || a.json["flutter_points"].empty())  // else in the airframe's section above
                r << fmt::format("V-g-f {}: ![vgf](plots/vgf_{}.png)\n\n", a.label, a.name);
        r << "Plot messages: `plots/plot.log`.\n";
    }
    writeFileAtomic(dir + "/report.md", r.str());
    spdlog::info("whirl run: {} analyses, {} maps; report {}/report.md ({:.0f} s)", an.size(), maps.size(), dir, elapsed);
    if (o.json) printJson(sum);
    else
        for (const auto& a : an) std::cout << fmt::format("{}: V_F = {}\n", a.name, vfText(a));
    // the convergence policy (README "Convergence"): a critical speed that is not trustworthy fails the run
    std::vector<std::string> untrusted;
    for (const auto& a : an)
        if (!a.critical_ok) untrusted.push_back(a.name);
    if (!untrusted.empty()) {
        if (st.accept_unconverged) {
            spdlog::warn("whirl run: the critical speed of {} is not trustworthy (see report.md, \"Convergence\"); accepted",
                         fmt::join(untrusted, ", "));
        } else {
            spdlog::error("whirl run: the critical speed of {} is not trustworthy (see report.md, \"Convergence\"); exit code 3 "
                          "(accept with flutter.accept_unconverged: true in the study file)",
                          fmt::join(untrusted, ", "));
            throw QuietExit{3};
        }
    }
}

}  // namespace

void registerStudyCommands(CLI::App& app) {
    {
        auto* c = app.add_subcommand("sweep", "Identify every TM set of a study file (cases x speeds) in parallel; resumable: an "
                                              "interrupted sweep recomputes only unfinished points. Under mpirun the ranks "
                                              "share the points; --shard I/N and --merge DIR for job arrays (README 'Large "
                                              "sweeps')");
        auto a = std::make_shared<SweepArgs>();
        c->add_option("STUDY", a->file, "Study file (YAML, kind: study)")->check(CLI::ExistingFile);
        c->add_option("--out", a->out, "Output folder (TM files, points/, manifest.json)");
        c->add_option("--jobs", a->jobs, "Points in parallel (0 = all cores; per MPI rank)")->check(CLI::NonNegativeNumber);
        c->add_flag("--quick", a->quick, "The study's quick variant");
        c->add_flag("--json", a->json, "JSON summary on stdout");
        c->add_option("--shard", a->shard,
                      "I/N: compute only shard I of N (1-based; point k, counted from 0, belongs to shard k mod N + 1); I "
                      "or N left out (/N, slurm): SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT");
        c->add_option("--merge", a->merge, "DIR: join the shards in DIR into the TM files and manifest (all must be done)");
        addForceOption(c, a->force);
        c->callback([a] { runSweepCommand(*a); });
    }
    {
        auto* c = app.add_subcommand("run", "Run a study end to end: TM sets (cached), mass removal, flutter (HR and TM), stability "
                                            "maps, plots and report.md; default study: models/study-2dof.yaml");
        auto o = std::make_shared<RunOptions>();
        c->add_option("STUDY", o->file, "Study file (YAML, kind: study); default: models/study-2dof.yaml of the installation")
            ->check(CLI::ExistingFile);
        c->add_option("--out", o->out, "Output folder (default run-<study name>[-quick])");
        c->add_option("--jobs", o->jobs, "Points in parallel (0 = all cores)")->check(CLI::NonNegativeNumber);
        c->add_flag("--quick", o->quick, "The study's quick variant (fewer speeds, shorter record; CI)");
        c->add_flag("--json", o->json, "JSON summary on stdout");
        c->add_flag("--plots,!--no-plots", o->plots, "PNG plots with scripts/*.py (default on; --no-plots: no Python needed)");
        addForceOption(c, o->force);
        c->callback([o] {
            if (o->file.empty()) o->file = dataDir("models") + "/study-2dof.yaml";
            runStudy(*o);
        });
    }
}

}  // namespace whirl::app
