// Flutter subcommands: `hr` (Houbolt-Reed derivatives and matrices of a propeller file), `flutter`
// (V-g-f of a modal model file, flutter points), `map` (whirl stability map at one airspeed).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "mpi.hpp"
#include "nastran_export.hpp"
#include "whirl/checksum.hpp"
#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/inputs/hr_propeller_file.hpp"
#include "whirl/inputs/model_file.hpp"
#include "whirl/flutter/stability_map.hpp"
#include "whirl/hdf5_io.hpp"
#include "whirl/io.hpp"
#include "whirl/limits.hpp"

namespace whirl::app {
namespace {
using nlohmann::ordered_json;
using namespace whirl::flutter;
namespace fs = std::filesystem;

ordered_json mat6(const Mat6d& A) {
    ordered_json j = ordered_json::array();
    for (int i = 0; i < 6; ++i) {
        std::vector<double> row(6);
        for (int k = 0; k < 6; ++k) row[k] = A(i, k);
        j.push_back(row);
    }
    return j;
}

ordered_json derivativesJson(const HrDerivatives& d) {
    return {{"Cy_theta", d.Cy_theta}, {"Cy_psi", d.Cy_psi}, {"Cz_theta", d.Cz_theta}, {"Cz_psi", d.Cz_psi},
            {"Cm_theta", d.Cm_theta}, {"Cm_psi", d.Cm_psi}, {"Cn_theta", d.Cn_theta}, {"Cn_psi", d.Cn_psi},
            {"Cy_q", d.Cy_q},         {"Cy_r", d.Cy_r},     {"Cz_q", d.Cz_q},         {"Cz_r", d.Cz_r},
            {"Cm_q", d.Cm_q},         {"Cm_r", d.Cm_r},     {"Cn_q", d.Cn_q},         {"Cn_r", d.Cn_r},
            {"I1", d.I1},             {"I2", d.I2},         {"I3", d.I3}};
}

ordered_json conventionsJson() {
    return {{"frame", kFrameP},
            {"dof_order", {"x", "y", "z", "phi", "theta", "psi"}},
            {"load_order", {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}},
            {"load_sign", kLoadSign},
            {"unit_system", kUnitSystem}};
}

std::string matText(const Mat6d& A) {
    std::string s;
    for (int i = 0; i < 6; ++i) {
        s += fmt::format("    {:>3}", kLoadNames[i]);
        for (int k = 0; k < 6; ++k) s += fmt::format(" {:>12.5g}", A(i, k));
        s += "\n";
    }
    return s;
}

// ---- whirl hr ----
// `whirl hr --nastran`: K, D + G per airspeed as DMIG (nastran_export.hpp). The matrices are packed as a TM set
// with H(omega = 0) = K and H(omega = 1) = K + i (D + G) so that the export's unit and axes operations are the
// TM ones (whirl/tm/ops.hpp); they are linear, so K and D + G come back unchanged in form.
void exportHrNastran(const std::string& file, const HouboltReedPropeller& hr, const std::vector<double>& speeds, LiftLag lag,
                     const NastranExportOptions& o) {
    tm::TransferMatrixSet t;
    t.resize(speeds.size(), 2);
    t.V = speeds;
    t.freq = {0.0, 1.0 / (2.0 * kPi)};
    t.rotation = toString(hr.params().sense);
    t.omega = hr.params().omega_rot;
    t.rho = hr.params().rho;
    t.gyroscopic_included = hr.params().polar_inertia > 0;
    const Mat6d G = hr.gyroscopic();
    for (std::size_t a = 0; a < speeds.size(); ++a) {
        const Mat6d K = hr.stiffness(speeds[a]), DG = hr.damping(speeds[a]) + G;
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                t.at(a, 0, i, j) = K(i, j);
                t.at(a, 1, i, j) = {K(i, j), DG(i, j)};
            }
    }
    applyNastranExportFrame(t, o);
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    ExportSource src;
    src.kind = "Houbolt-Reed propeller of the propeller file";
    src.file = file;
    src.file_hash = hashText(bytes.str());
    src.producer = "whirl hr --nastran";
    src.notes.push_back(fmt::format("{}; rho = {} kg/m^3; Theodorsen lift lag {} (Houbolt-Reed strip theory).", hr.describe(),
                                    hr.params().rho, toString(lag)));
    writeNastranExport(t, o, src, true);
}

// rho: the --rho option when given, otherwise the propeller file's operating.rho (one default: the file's)
void runHr(const std::string& file, const std::vector<double>& speeds, std::optional<double> rho_opt, LiftLag lag, bool json,
           const NastranExportOptions& nx) {
    if (!nx.dir.empty()) checkNastranExportOptions(nx);
    if (speeds.empty()) throw InputError("command line", 0, "--v", "give at least one airspeed");
    limits::checkCount(static_cast<double>(speeds.size()), limits::kMaxSpeeds, "airspeeds", "command line", 0, "--v");
    for (double v : speeds)
        if (!(v > 0.0)) throw InputError("command line", 0, "--v", "airspeeds must be > 0 m/s", fmt::format("{:g}", v));
    if (rho_opt && !(*rho_opt > 0.0)) throw InputError("command line", 0, "--rho", "must be > 0 kg/m^3", fmt::format("{}", *rho_opt));
    HouboltReedParams p = hrParamsFromPropellerFile(file);
    const double file_rho = p.rho;
    if (rho_opt) p.rho = *rho_opt;
    const double rho = p.rho;
    if (!(rho > 0.0))  // a propeller file for vacuum runs (operating.rho: 0) has no Houbolt-Reed loads
        throw InputError(file, 0, "operating.rho", "Houbolt-Reed matrices need an air density > 0 (give --rho)", fmt::format("{}", rho));
    p.lift_lag = lag;
    const HouboltReedPropeller hr(p);
    ordered_json out;
    out["file"] = file;
    out["model"] = hr.describe();
    out["conventions"] = conventionsJson();
    out["units"] = {{"K", "N/m, N, N m/m, N m/rad (SI: load per DOF)"}, {"D", "load per DOF rate (s)"}, {"G", "load per DOF rate (s)"},
                    {"derivatives", "- (thesis Eq. 2.18/2.19 normalisation, f = 2 pi q R^3)"}};
    out["n_blades"] = p.n_blades;
    out["radius_m"] = p.radius;
    out["omega_rad_s"] = p.omega_rot;
    out["rotation"] = toString(p.sense);
    out["rho_kg_m3"] = rho;
    out["rho_source"] = rho_opt ? fmt::format("--rho (the propeller file's operating.rho is {} kg/m^3)", file_rho)
                                : std::string("the propeller file's operating.rho");
    out["lift_slope_per_rad"] = p.lift_slope;
    out["lift_lag"] = toString(lag);
    out["polar_inertia_kg_m2"] = p.polar_inertia;
    out["finite_blade_correction"] = false;
    out["G"] = mat6(hr.gyroscopic());
    out["H"] = "H(omega) = K + i omega (D + G), loads by the propeller on the hub node";
    ordered_json arr = ordered_json::array();
    std::string text = fmt::format("{}\n{}\nrho = {} kg/m^3 ({})\nframe P, DOF order [x, y, z, phi, theta, psi], SI\n", file,
                                   hr.describe(), rho, out["rho_source"].get<std::string>());
    for (double V : speeds) {
        const HrDerivatives d = hr.derivatives(V);
        const double J = kPi * V / (p.omega_rot * p.radius);
        arr.push_back({{"v_m_s", V},
                       {"advance_ratio", J},
                       {"mu", V / (p.omega_rot * p.radius)},
                       {"derivatives", derivativesJson(d)},
                       {"K", mat6(hr.stiffness(V))},
                       {"D", mat6(hr.damping(V))}});
        text += fmt::format("\nV = {:g} m/s (J = {:.4f})\n  derivatives:", V, J);
        const ordered_json dj = derivativesJson(d);
        int c = 0;
        for (auto it = dj.begin(); it != dj.end(); ++it, ++c)
            text += fmt::format("{}{} = {:.6g}", c % 4 == 0 ? "\n    " : "   ", it.key(), it.value().get<double>());
        text += "\n  K (stiffness):\n" + matText(hr.stiffness(V)) + "  D (damping):\n" + matText(hr.damping(V));
    }
    text += "\nG (gyroscopic, H_gyro = i omega G):\n" + matText(hr.gyroscopic());
    out["speeds"] = arr;
    requireFinite(out, file);  // e.g. an extreme chord: an error naming the input, never a null
    if (!nx.dir.empty()) exportHrNastran(file, hr, speeds, lag, nx);
    if (json) printJson(out);
    else std::cout << text;
}

// Progress with ETA on stderr (info level), at most every 10 %.
struct Progress {
    std::string what;
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    int last = -1;
    void operator()(std::size_t done, std::size_t total) {
        const int pct = static_cast<int>(100.0 * done / total);
        if (pct / 10 == last / 10 && done != total) return;
        last = pct;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (el < 1.0) return;  // short runs stay quiet
        const double eta = done ? el * (total - done) / done : 0.0;
        spdlog::info("{}: {}/{} ({}%), elapsed {:.1f} s, ETA {:.1f} s", what, done, total, pct, el, eta);
    }
};

std::string modeName(const ModalModelFile& m, int j) {
    return j < static_cast<int>(m.model.mode_names.size()) && !m.model.mode_names[j].empty() ? m.model.mode_names[j]
                                                                                             : fmt::format("mode {}", j + 1);
}

ordered_json inputsJson(const ModalModelFile& m, const std::string& method, double rho) {
    ordered_json props = ordered_json::array();
    for (const auto& p : m.propellers)
        props.push_back({{"name", p.name}, {"model", p.model}, {"source", p.source}, {"description", p.description},
                         {"added_polar_inertia_kg_m2", p.added_polar_inertia},
                         {"tm_checks", p.checks}});  // TM attributes checked against the attachment and the run (issue 10 §2)
    return {{"file", m.file},
            {"name", m.name},
            {"model_hash", m.hash},
            {"whirl_version", whirl::version()},
            {"method", method},
            {"rho_kg_m3", rho},
            {"n_modes", m.model.size()},
            {"file_units", m.units},
            {"airframe_aero", m.aero_kind},
            {"airframe_aero_dlm", m.dlm ? ordered_json{{"mach", m.dlm->input.mach},
                                                       {"b_ref_m", m.dlm->input.b_ref},
                                                       {"k_list", m.dlm->input.k_list},
                                                       {"n_boxes", m.dlm->input.lattice->size()},
                                                       {"q_cache", {{"file", m.dlm->input.cache_path},
                                                                    {"key", m.dlm->key},
                                                                    {"status", m.dlm->cache_status}}}}
                                        : ordered_json(nullptr)},
            {"propellers", props},
            {"model_warnings", m.warnings},  // inputs implausible for the declared units (logged when read)
            {"conventions", conventionsJson()}};
}

std::string csvHeader(const ModalModelFile& m, const std::string& method, double rho) {
    return fmt::format(
        "# whirl {} | model {} (hash {}) | method {} | rho {:g} kg/m^3 | units SI | frame P per propeller ({}) | DOF order "
        "x,y,z,phi,theta,psi\n",
        whirl::version(), m.file, m.hash, method, rho, kFrameP);
}

// ---- whirl flutter ----
std::string pointKind(const FlutterPoint& fp) {
    if (fp.below_range) return fp.divergence ? "divergence at or below v_min" : "onset at or below v_min";
    if (fp.divergence) return fp.onset ? "divergence" : "divergence recovery";
    return fp.onset ? "onset" : "recovery";
}

// "backward whirl" (one propeller) or "left: backward whirl; right: forward whirl"; "" when no hub tilts
std::string whirlText(const std::vector<HubWhirl>& hw) {
    std::vector<std::string> parts;
    for (const auto& h : hw) {
        if (h.direction == "none") continue;
        const std::string d = h.direction == "planar" ? "planar hub tilt (no whirl)" : h.direction + " whirl";
        parts.push_back(hw.size() == 1 ? d : h.propeller + ": " + d);
    }
    return fmt::format("{}", fmt::join(parts, "; "));
}

std::string pointText(const std::string& name, const FlutterPoint& fp) {
    std::string s;
    if (fp.below_range)
        s = fmt::format("{}: unstable already at the first speed V = {:.4f} m/s ({}; onset at or below it){}", name, fp.V,
                        fp.divergence ? "divergence, f = 0" : fmt::format("f = {:.4f} Hz", fp.f_hz),
                        fp.converged ? "" : " [root not converged]");
    else
        s = fmt::format("{}: V_{} = {:.4f} m/s, f = {:.4f} Hz ({}){}", name, fp.divergence ? "D" : "F", fp.V, fp.f_hz,
                        pointKind(fp), fp.converged ? "" : " [not converged: interpolated]");
    if (fp.extrapolated) s += " [extrapolated TM data: not a clean point]";
    return s;
}

// a flutter point of flutter.json as the solver's struct (for the texts) and its name with the whirl direction
FlutterPoint fpOf(const ordered_json& fp) {
    FlutterPoint p;
    p.V = fp["v_m_s"].get<double>();
    p.f_hz = fp["f_hz"].get<double>();
    p.onset = fp["onset"].get<bool>();
    p.below_range = fp["below_range"].get<bool>();
    p.divergence = fp["divergence"].get<bool>();
    p.converged = fp["converged"].get<bool>();
    p.extrapolated = fp["extrapolated"].get<bool>();
    return p;
}
std::string pointName(const ordered_json& fp) {
    const std::string w = fp["whirl"].get<std::string>();
    return fp["name"].get<std::string>() + (w.empty() ? "" : " (" + w + ")");
}

}  // namespace

void requireFinite(const nlohmann::ordered_json& j, const std::string& input, const std::string& path) {
    if (j.is_number_float()) {
        if (!std::isfinite(j.get<double>()))
            throw Error(fmt::format("{}: the result field '{}' is not finite ({}): the input gives no valid result there "
                                    "(check the model's values)",
                                    input, path.empty() ? "(root)" : path, j.get<double>()));
    } else if (j.is_object()) {
        for (auto it = j.begin(); it != j.end(); ++it) requireFinite(it.value(), input, path.empty() ? it.key() : path + "." + it.key());
    } else if (j.is_array()) {
        for (std::size_t i = 0; i < j.size(); ++i) requireFinite(j[i], input, fmt::format("{}[{}]", path, i));
    }
}

namespace {
void runFlutter(const std::string& file, const std::string& method_s, const std::string& vrange, const std::string& outdir,
                bool json, bool accept, bool force) {
    const ordered_json out =
        analyseFlutter(file, method_s, vrange.empty() ? std::vector<double>{} : parseRange(vrange, "--v-range"), outdir, force);
    if (json) printJson(out);
    else {
        for (const auto& fp : out["flutter_points"]) std::cout << pointText(pointName(fp), fpOf(fp)) << "\n";
        if (out["flutter_points"].empty())
            std::cout << fmt::format("no flutter point in {:g}..{:g} m/s\n", out["speeds_m_s"].front().get<double>(),
                                     out["speeds_m_s"].back().get<double>());
        if (!out["converged"].get<bool>())
            std::cout << fmt::format("NOT CONVERGED: {} warning(s), see warning_messages in flutter.json\n",
                                     out["warnings"].get<int>());
    }
    exitOnUntrustedCriticalSpeed(out, file, accept);
}

}  // namespace

void exitOnUntrustedCriticalSpeed(const ordered_json& out, const std::string& file, bool accept) {
    const ordered_json& cv = out["convergence"];
    if (cv["critical_ok"].get<bool>()) return;
    const std::size_t n = cv["issues"].size();
    const std::string first = n ? cv["issues"][0].get<std::string>() : std::string();
    if (accept || cv["accepted"].get<bool>()) {
        spdlog::warn("{}: the critical speed is not trustworthy ({} issue(s), first: {}); accepted", file, n, first);
        return;
    }
    spdlog::error("{}: the critical speed is not trustworthy ({} issue(s), first: {}); the outputs are written and marked; exit "
                  "code 3 (accept with flutter.accept_unconverged: true or --accept-unconverged; README \"Convergence\")",
                  file, n, first);
    throw QuietExit{3};
}

ordered_json analyseFlutter(const std::string& file, const std::string& method_s, const std::vector<double>& speeds_in,
                            const std::string& outdir, bool force) {
    const ModalModelFile m = loadModalModelFile(file);
    const std::vector<double> speeds = speeds_in.empty() ? m.speeds : speeds_in;
    checkSpeeds(m, speeds, speeds_in.empty() ? file + " (flutter.v_min/v_max/n_speeds)" : "--v-range");
    SolverOptions o;
    o.method = method_s.empty() ? m.method : (method_s == "pk" ? Method::PK : Method::GMethod);
    const std::string method = toString(o.method);
    Progress prog{fmt::format("flutter {} ({})", file, method)};
    if (speeds.size() >= 50) o.progress = std::ref(prog);
    spdlog::info("{}: {} modes, {} propellers, airframe aero {}, {} speeds {:g}..{:g} m/s, {}", file, m.model.size(),
                 m.propellers.size(), m.aero_kind, speeds.size(), speeds.front(), speeds.back(), method);
    StagedOutputDir od(outdir, "whirl flutter", "--out", modelFileRules(m, force));  // checked before computing; swapped in at the end
    const fs::path stage(od.staging());
    const FlutterResult r = solveFlutter(m.model, speeds, o);

    const std::string header = csvHeader(m, method, m.rho);
    std::vector<h5::Dataset> ds;
    std::vector<std::string> outputs;
    ordered_json modes = ordered_json::array();
    const bool has_k = m.model.aero.has_value();
    auto num = [](double x) { return fmt::format("{:.10g}", x); };
    for (const auto& b : r.modes) {
        const int j = b.index;
        std::string csv = header + fmt::format("# {} (branch {}): V-g-f table; g is empty for a non-oscillatory root "
                                               "(f = 0: judged by sigma){}\n",
                                               modeName(m, j), j + 1, has_k ? "" : "; k is empty without airframe aerodynamics");
        csv += "V,g,f,sigma,omega,k,oscillatory,converged,extrapolated\nm/s,-,Hz,1/s,rad/s,-,-,-,-\n";
        std::vector<double> V, g, f, sg, om, k;
        std::vector<int> osc, conv, extr;
        ordered_json gj = ordered_json::array(), kj = ordered_json::array();
        for (const auto& p : b.points) {
            csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", num(p.V), p.oscillatory ? num(p.g) : "", num(p.f_hz), num(p.sigma),
                               num(p.omega), has_k ? num(p.k) : "", p.oscillatory ? 1 : 0, p.converged ? 1 : 0,
                               p.extrapolated ? 1 : 0);
            V.push_back(p.V);
            g.push_back(p.g);
            f.push_back(p.f_hz);
            sg.push_back(p.sigma);
            om.push_back(p.omega);
            k.push_back(p.k);
            osc.push_back(p.oscillatory ? 1 : 0);
            conv.push_back(p.converged ? 1 : 0);
            extr.push_back(p.extrapolated ? 1 : 0);
            gj.push_back(p.oscillatory ? ordered_json(p.g) : ordered_json(nullptr));
            if (has_k) kj.push_back(p.k);
        }
        const std::string name = fmt::format("vgf_mode_{:02d}.csv", j + 1);
        writeFileAtomic((stage / name).string(), csv);
        outputs.push_back((fs::path(outdir) / name).string());
        const std::string grp = fmt::format("mode_{:02d}/", j + 1);
        for (auto [nm, vec] : {std::pair<const char*, std::vector<double>*>{"V", &V}, {"g", &g}, {"f_hz", &f},
                               {"sigma", &sg}, {"omega", &om}, {"k", &k}})
            ds.push_back({grp + nm, {vec->size()}, *vec});
        ds.push_back({grp + "oscillatory", {osc.size()}, std::vector<double>(osc.begin(), osc.end())});
        ds.push_back({grp + "converged", {conv.size()}, std::vector<double>(conv.begin(), conv.end())});
        ds.push_back({grp + "extrapolated", {extr.size()}, std::vector<double>(extr.begin(), extr.end())});
        ordered_json mj = {{"mode", j + 1}, {"name", modeName(m, j)}, {"v_m_s", V}, {"g", gj}, {"f_hz", f}, {"sigma_1_s", sg},
                           {"oscillatory", osc}, {"converged", conv}, {"extrapolated", extr}};
        if (has_k) mj["k"] = kj;
        modes.push_back(mj);
    }
    ordered_json fps = ordered_json::array();
    for (const auto& fp : r.flutter_points) {
        const std::vector<HubWhirl> hw = hubWhirl(m.model, fp.shape, fp.omega);
        ordered_json wj = ordered_json::array();
        for (const auto& h : hw)
            wj.push_back({{"propeller", h.propeller}, {"direction", fp.divergence ? std::string("none") : h.direction},
                          {"circularity", h.circularity}, {"tilt_rad", h.tilt},
                          {"theta_rad", {h.theta.real(), h.theta.imag()}}, {"psi_rad", {h.psi.real(), h.psi.imag()}}});
        fps.push_back({{"mode", fp.mode + 1}, {"name", modeName(m, fp.mode)}, {"whirl", fp.divergence ? std::string() : whirlText(hw)},
                       {"v_m_s", fp.V}, {"f_hz", fp.f_hz}, {"omega_rad_s", fp.omega}, {"onset", fp.onset}, {"kind", pointKind(fp)},
                       {"below_range", fp.below_range}, {"divergence", fp.divergence}, {"converged", fp.converged},
                       {"extrapolated", fp.extrapolated}, {"clean", fp.clean()}, {"whirl_per_propeller", wj}});
        ordered_json sj = ordered_json::array();  // modal coordinates of the model's modes, in its order
        for (Eigen::Index i = 0; i < fp.shape.size(); ++i) sj.push_back({fp.shape(i).real(), fp.shape(i).imag()});
        fps.back()["shape"] = sj;
    }
    ordered_json out = inputsJson(m, method, m.rho);
    out["units"] = {{"v", "m/s"}, {"g", "- (2 sigma / omega; null for a non-oscillatory root)"}, {"f", "Hz"}, {"sigma", "1/s"},
                    {"omega", "rad/s"}, {"k", "- (omega b / V)"},
                    {"shape", "- (flutter_points[].shape: eigenvector q over the model's modes in file order, [re, im] per "
                              "mode, unit 2-norm, largest component real; physical motion = Phi q)"}};
    out["speeds_m_s"] = speeds;
    out["flutter_points"] = fps;
    out["modes"] = modes;
    std::vector<std::string> msgs = r.warning_messages;
    bool inputs_converged = true;
    for (const auto& p : m.propellers)
        for (const auto& w : p.input_warnings) {
            spdlog::warn("{}", w);
            msgs.push_back(w);
            inputs_converged = false;
        }
    out["converged"] = r.converged() && inputs_converged;
    out["inputs_converged"] = inputs_converged;
    {
        ConvergenceVerdict cv = assessConvergence(r);
        for (const auto& p : m.propellers)
            for (const auto& w : p.input_warnings) cv.issues.push_back(w);
        cv.critical_ok = cv.issues.empty();
        out["convergence"] = {
            {"policy", "the critical speed (lowest onset) is trustworthy when every root and flutter point up to it converged, the onset "
                       "was located on the propellers' own data (not extrapolated) and the inputs raised no warning; otherwise the "
                       "exit code is 3 unless accepted (flutter.accept_unconverged or --accept-unconverged); README \"Convergence\""},
            {"critical_ok", cv.critical_ok},
            {"v_critical_m_s", std::isfinite(cv.v_critical) ? ordered_json(cv.v_critical) : ordered_json(nullptr)},
            {"issues", cv.issues},
            {"beyond_critical", cv.beyond_critical},
            {"accepted", m.accept_unconverged}};
    }
    out["warnings"] = msgs.size();
    out["warning_messages"] = msgs;
    requireFinite(out, file);
    const std::string h5file = (fs::path(outdir) / "vgf.h5").string(), jfile = (fs::path(outdir) / "flutter.json").string();
    outputs.push_back(h5file);
    outputs.push_back(jfile);
    out["outputs"] = outputs;
    h5::writeFile((stage / "vgf.h5").string(), ds,
                  {{"whirl_version", whirl::version()}, {"model_file", m.file}, {"model_hash", m.hash}, {"method", method},
                   {"rho_kg_m3", fmt::format("{:g}", m.rho)},
                   {"units", "SI: V m/s, g -, f_hz Hz, sigma 1/s, omega rad/s, k -; g = NaN where oscillatory = 0, k = NaN "
                             "without airframe aerodynamics"},
                   {"frame", kFrameP}, {"model_text", m.text}});
    writeFileAtomic((stage / "flutter.json").string(), out.dump(2) + "\n");
    od.commit();
    for (const auto& fp : out["flutter_points"]) spdlog::info("flutter point: {}", pointText(pointName(fp), fpOf(fp)));
    if (r.flutter_points.empty()) spdlog::info("no flutter point in {:g}..{:g} m/s", speeds.front(), speeds.back());
    if (!out["converged"].get<bool>())
        spdlog::warn("{}: NOT CONVERGED: {} warning(s); the results in {} are marked converged = false where it failed",
                     file, msgs.size(), outdir);
    return out;
}

namespace {
// ---- whirl map ----
void runMap(const std::string& file, double V, const std::string& grid, const std::string& method_s, const std::string& outdir,
            bool json, bool force) {
    const ordered_json out = analyseMap(file, V, grid, method_s, outdir, force);
    if (json) printJson(out);
    else std::cout << fmt::format("{} of {} grid points unstable at V = {:g} m/s; {} boundary points; outputs in {}\n",
                                  out["n_unstable"].get<std::size_t>(), out["critical_damping"].size() * out["x"]["values"].size(),
                                  V, out["boundary"].size(), outdir);
}
}  // namespace

ordered_json analyseMap(const std::string& file, double V, const std::string& grid, const std::string& method_s,
                        const std::string& outdir, bool force) {
    const ModalModelFile m = loadModalModelFile(file);
    checkSpeeds(m, {V}, "--v");
    const std::vector<MapAxis> axes = parseMapGrid(grid, m.model, "command line");
    MapOptions o;
    o.solver.method = method_s.empty() ? m.method : (method_s == "pk" ? Method::PK : Method::GMethod);
    const std::string method = toString(o.solver.method);
    Progress prog{fmt::format("map {} ({})", file, method)};
    o.progress = std::ref(prog);
    StagedOutputDir od(outdir, "whirl map", "--out", modelFileRules(m, force));  // checked before computing; swapped in at the end
    const StabilityMap map = stabilityMap(m.model, V, axes[0], axes[1], o);
    auto unit = [](const MapAxis& a) { return a.kind == "k" ? std::string("N m/rad (modal stiffness)") : std::string("rad/s"); };
    const std::string header = csvHeader(m, method, m.rho) + fmt::format("# stability map at V = {:g} m/s\n", V);
    std::string csv = header + fmt::format("{},{},g_max,mode,f,stable\n{},{},-,-,Hz,-\n", axes[0].spec, axes[1].spec,
                                           axes[0].kind == "k" ? "N m/rad" : "rad/s", axes[1].kind == "k" ? "N m/rad" : "rad/s");
    const std::size_t nx = axes[0].values.size(), ny = axes[1].values.size();
    ordered_json gj = ordered_json::array();
    for (std::size_t iy = 0; iy < ny; ++iy) {
        std::vector<double> row;
        for (std::size_t ix = 0; ix < nx; ++ix) {
            const std::size_t i = iy * nx + ix;
            csv += fmt::format("{:.10g},{:.10g},{:.10g},{},{:.10g},{}\n", axes[0].values[ix], axes[1].values[iy], map.g[i],
                               map.mode[i] + 1, map.f_hz[i], map.g[i] < 0 ? 1 : 0);
            row.push_back(map.g[i]);
        }
        gj.push_back(row);
    }
    std::string bcsv = header + fmt::format("{},{},mode,f,along\n{},{},-,Hz,-\n", axes[0].spec, axes[1].spec,
                                            axes[0].kind == "k" ? "N m/rad" : "rad/s", axes[1].kind == "k" ? "N m/rad" : "rad/s");
    ordered_json bj = ordered_json::array();
    for (const auto& b : map.boundary) {
        bcsv += fmt::format("{:.10g},{:.10g},{},{:.10g},{}\n", b.x, b.y, b.mode + 1, b.f_hz, b.along_x ? "x" : "y");
        bj.push_back({{"x", b.x}, {"y", b.y}, {"mode", b.mode + 1}, {"name", modeName(m, b.mode)}, {"f_hz", b.f_hz},
                      {"along", b.along_x ? "x" : "y"}, {"converged", b.converged}});
    }
    const fs::path d(outdir), stage(od.staging());
    writeFileAtomic((stage / "map.csv").string(), csv);
    writeFileAtomic((stage / "boundary.csv").string(), bcsv);
    std::size_t unstable = 0;
    for (double g : map.g) unstable += g >= 0.0;
    ordered_json out = inputsJson(m, method, m.rho);
    out["v_m_s"] = V;
    out["x"] = {{"parameter", axes[0].spec}, {"mode", axes[0].mode + 1}, {"unit", unit(axes[0])}, {"values", axes[0].values}};
    out["y"] = {{"parameter", axes[1].spec}, {"mode", axes[1].mode + 1}, {"unit", unit(axes[1])}, {"values", axes[1].values}};
    out["critical_damping"] = gj;
    out["critical_damping_definition"] = "largest g = 2 sigma / omega over the modes (+1: non-oscillatory root with sigma > 0)";
    out["n_unstable"] = unstable;
    out["boundary"] = bj;
    std::size_t bad = 0;
    for (char c : map.converged) bad += c ? 0 : 1;
    for (const auto& b : map.boundary) bad += b.converged ? 0 : 1;
    out["n_not_converged"] = bad;  // grid points with a root that did not converge, boundary points not located
    out["converged"] = bad == 0;
    if (bad) spdlog::warn("map {}: NOT CONVERGED at {} grid or boundary points (marked converged = false)", file, bad);
    out["outputs"] = {(d / "map.csv").string(), (d / "boundary.csv").string(), (d / "map.json").string()};
    requireFinite(out, file);
    writeFileAtomic((stage / "map.json").string(), out.dump(2) + "\n");
    od.commit();
    spdlog::info("map: {} of {} grid points unstable, {} boundary points", unstable, map.g.size(), map.boundary.size());
    return out;
}

// ---- whirl macx ----
// MACX (Vacher et al. 2010) between the modes of two analyses at one airspeed, e.g. HR vs TM.
ModesAt solveModesAt(const std::string& file, double V, const std::string& method_s, const std::string& opt) {
    ModesAt m{file, loadModalModelFile(file), {}};
    if (!(V > 0)) throw InputError("command line", 0, opt, "airspeed must be > 0", fmt::format("{:g}", V));
    checkSpeeds(m.model, {V}, opt);
    SolverOptions o;
    o.method = method_s.empty() ? m.model.method : (method_s == "pk" ? Method::PK : Method::GMethod);
    // one speed: the modes are what is asked for, not flutter points ("unstable at the first speed" is no news)
    o.find_flutter_points = false;
    m.result = solveFlutter(m.model.model, {V}, o);
    return m;
}

namespace {
void requireSameSize(const ModesAt& a, const ModesAt& b) {
    if (a.model.model.size() != b.model.model.size())
        throw InputError(b.file, 0, "structure.n_modes", "both models need the same number of modes",
                         fmt::format("{} vs {}", a.model.model.size(), b.model.model.size()));
}
}  // namespace

std::vector<double> macxOfModes(const ModesAt& pa, const ModesAt& pb, const std::vector<int>& modes) {
    requireSameSize(pa, pb);
    std::vector<double> out;
    for (int m : modes) {
        const ModeBranch *a = nullptr, *b = nullptr;
        for (const auto& br : pa.result.modes)
            if (br.index + 1 == m) a = &br;
        for (const auto& br : pb.result.modes)
            if (br.index + 1 == m) b = &br;
        if (!a || !b) throw InputError(pa.file, 0, "modes", fmt::format("the model has no mode {}", m), fmt::format("{}", m));
        out.push_back(macx(a->points.front().shape, b->points.front().shape));
    }
    return out;
}

void runMacx(const std::string& fa, const std::string& fb, double V, const std::string& method_s, bool json) {
    const ModesAt pa = solveModesAt(fa, V, method_s, "--v"), pb = solveModesAt(fb, V, method_s, "--v");
    requireSameSize(pa, pb);
    const ModalModelFile &ma = pa.model, &mb = pb.model;
    const FlutterResult &ra = pa.result, &rb = pb.result;
    std::vector<VecXc> sa, sb;
    ordered_json ja = ordered_json::array(), jb = ordered_json::array();
    for (const auto& br : ra.modes) {
        sa.push_back(br.points.front().shape);
        ja.push_back({{"mode", br.index + 1}, {"name", modeName(ma, br.index)}, {"f_hz", br.points.front().f_hz}, {"g", br.points.front().g}});
    }
    for (const auto& br : rb.modes) {
        sb.push_back(br.points.front().shape);
        jb.push_back({{"mode", br.index + 1}, {"name", modeName(mb, br.index)}, {"f_hz", br.points.front().f_hz}, {"g", br.points.front().g}});
    }
    const MatXd X = macxMatrix(sa, sb);
    ordered_json rows = ordered_json::array();
    for (int i = 0; i < X.rows(); ++i) {
        std::vector<double> r(X.cols());
        for (int j = 0; j < X.cols(); ++j) r[j] = X(i, j);
        rows.push_back(r);
    }
    if (json) {
        printJson({{"v_m_s", V}, {"a", fa}, {"b", fb}, {"modes_a", ja}, {"modes_b", jb}, {"macx", rows},
                   {"definition", "MACX(a,b) = (|a^H b| + |a^T b|)^2 / ((a^H a + |a^T a|)(b^H b + |b^T b|))"}});
        return;
    }
    std::cout << fmt::format("MACX at V = {:g} m/s: rows {} , columns {}\n", V, fa, fb);
    for (int i = 0; i < X.rows(); ++i) {
        std::cout << fmt::format("  {:>12}", ja[i]["name"].get<std::string>());
        for (int j = 0; j < X.cols(); ++j) std::cout << fmt::format(" {:8.4f}", X(i, j));
        std::cout << "\n";
    }
}

void registerFlutterCommands(CLI::App& app) {
    {
        auto* c = app.add_subcommand("hr", "Houbolt-Reed propeller derivatives and 6x6 matrices K, D, G of a propeller file "
                                           "(frame P, SI; H = K + i omega (D + G)).");
        auto file = std::make_shared<std::string>();
        auto v = std::make_shared<std::vector<double>>();
        auto rho = std::make_shared<double>(0.0);
        auto lag = std::make_shared<std::string>(toString(HouboltReedParams{}.lift_lag));
        auto json = std::make_shared<bool>(false);
        c->add_option("FILE", *file, "Propeller model file (YAML)")->required()->check(CLI::ExistingFile);
        c->add_option("--v", *v, "Airspeeds (m/s), comma separated")->required()->delimiter(',');
        auto* rho_opt = c->add_option("--rho", *rho, "Air density (kg/m^3); default: operating.rho of the propeller file");
        c->add_option("--lag", *lag,
                      "Theodorsen lift deficiency at the blade's 1/rev reduced frequency: at_075R (one C(k) at 0.75 R, the "
                      "classical Houbolt-Reed derivatives of the thesis), per_strip (each strip at its own k) or none "
                      "(quasi-steady); README \"Houbolt-Reed\"")
            ->check(CLI::IsMember({"none", "per_strip", "at_075R"}))
            ->capture_default_str();
        c->add_flag("--json", *json, "JSON on stdout");
        auto nx = std::make_shared<NastranExportOptions>();
        addNastranExportOptions(c, *nx);
        c->callback([=] {
            if (nx->dir.empty())
                for (const char* opt : {"--units", "--turn-xy", "--axes", "--grid", "--refc"})
                    if (c->count(opt)) throw InputError("command line", 0, opt, "is an option of the DMIG export: give --nastran DIR too");
            runHr(*file, *v, rho_opt->count() ? std::optional<double>(*rho) : std::nullopt, liftLagFromString(*lag), *json, *nx);
        });
    }
    {
        auto* c = app.add_subcommand("flutter", "Flutter analysis of a modal model file (`kind: modal`): tracked V-g-f per mode, "
                                                "flutter points; CSV (with units row), HDF5 and JSON in --out.");
        auto file = std::make_shared<std::string>();
        auto method = std::make_shared<std::string>();
        auto vr = std::make_shared<std::string>();
        auto out = std::make_shared<std::string>();
        auto json = std::make_shared<bool>(false);
        c->add_option("FILE", *file, "Modal model file (YAML)")->required()->check(CLI::ExistingFile);
        c->add_option("--method", *method, "g (g-method, default of the file) or pk")->check(CLI::IsMember({"g", "pk"}));
        c->add_option("--v-range", *vr, "A:B:N: N airspeeds from A to B m/s; default: the file's flutter section");
        c->add_option("--out", *out, "Output directory")->required();
        c->add_flag("--json", *json, "JSON summary on stdout");
        auto accept = std::make_shared<bool>(false);
        c->add_flag("--accept-unconverged", *accept,
                    "Exit 0 although the critical speed is not trustworthy (unconverged roots or points up to it, an extrapolated "
                    "onset); without it such a run exits 3 after writing its marked outputs (README \"Convergence\")");
        auto force = std::make_shared<bool>(false);
        addForceOption(c, *force);
        c->callback([=] { runFlutter(*file, *method, *vr, *out, *json, *accept, *force); });
    }
    {
        auto* c = app.add_subcommand("macx", "MACX between the modes of two modal models at one airspeed (e.g. HR vs TM propeller)");
        auto a = std::make_shared<std::string>(), b = std::make_shared<std::string>(), method = std::make_shared<std::string>();
        auto v = std::make_shared<double>(0);
        auto json = std::make_shared<bool>(false);
        c->add_option("A", *a, "First modal model file")->required()->check(CLI::ExistingFile);
        c->add_option("B", *b, "Second modal model file")->required()->check(CLI::ExistingFile);
        c->add_option("--v", *v, "Airspeed (m/s)")->required();
        c->add_option("--method", *method, "g or pk")->check(CLI::IsMember({"g", "pk"}));
        c->add_flag("--json", *json, "JSON on stdout");
        c->callback([=] { runMacx(*a, *b, *v, *method, *json); });
    }
    {
        auto* c = app.add_subcommand("map", "Whirl stability map at one airspeed over two structural parameters "
                                            "(k_NAME: modal stiffness, omega_NAME: uncoupled frequency of a named mode).");
        auto file = std::make_shared<std::string>();
        auto V = std::make_shared<double>(0);
        auto grid = std::make_shared<std::string>();
        auto method = std::make_shared<std::string>();
        auto out = std::make_shared<std::string>();
        auto json = std::make_shared<bool>(false);
        c->add_option("FILE", *file, "Modal model file (YAML)")->required()->check(CLI::ExistingFile);
        c->add_option("--v", *V, "Airspeed (m/s)")->required();
        c->add_option("--grid", *grid, "\"k_theta=a:b:n,k_psi=c:d:m\" (or omega_theta=..., mode names of the file)")->required();
        c->add_option("--method", *method, "g or pk")->check(CLI::IsMember({"g", "pk"}));
        c->add_option("--out", *out, "Output directory")->required();
        c->add_flag("--json", *json, "JSON summary on stdout");
        auto force = std::make_shared<bool>(false);
        addForceOption(c, *force);
        c->callback([=] { runMap(*file, *V, *grid, *method, *out, *json, *force); });
    }
}

}  // namespace whirl::app
