// Subcommands of the multibody propeller: `trim` (steady operating points trimmed by collective pitch)
// and `simulate` (hub-load time series under prescribed hub motion, CSV).
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "whirl/checksum.hpp"
#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/io.hpp"
#include "whirl/limits.hpp"
#include "whirl/numbers.hpp"
#include "whirl/propeller/model_file.hpp"
#include "whirl/propeller/plausibility.hpp"
#include "whirl/sim/propeller_sim.hpp"
#include "whirl/sim/trim.hpp"

namespace whirl::app {
namespace {
using nlohmann::ordered_json;
using namespace whirl::propeller;
using namespace whirl::sim;

BladeModel parseBlades(const std::string& s) {
    if (s == "rigid") return BladeModel::Rigid;
    if (s == "modal") return BladeModel::Modal;
    if (s == "chain") return BladeModel::Chain;
    throw InputError("command line", 0, "--blades", "must be one of rigid|modal|chain", s);
}

ordered_json pointJson(const TrimPoint& tp, Inflow inflow) {
    const SteadyState& s = tp.steady;
    ordered_json j;
    j["v_m_s"] = tp.v;
    j["pitch_075_deg"] = tp.pitch_075 * kRadToDeg;
    j["thrust_n"] = s.thrust;
    j["torque_nm"] = s.torque;
    j["power_w"] = s.power;
    j["ct"] = tp.ct;
    j["cp"] = tp.cp;
    j["j"] = tp.j;
    j["efficiency"] = tp.efficiency;
    j["max_abs_cl"] = s.max_abs_cl;
    j["stalled"] = s.stalled;
    j["target"] = tp.target;
    j["tip_deflection"] = {{"flap_m", s.tip[0]}, {"lag_m", s.tip[1]}, {"torsion_rad", s.tip[2]}};
    j["newton_iterations"] = s.iterations;
    j["newton_residual"] = s.residual;
    j["steady_evaluations"] = tp.evaluations;
    j["trim_converged"] = tp.converged;
    j["trim_residual"] = tp.residual;
    if (!tp.converged) j["trim_message"] = tp.message;
    // the isolated blade at this trim (modal blades): an instability of its own, apart from any whirl
    j["blade_alone"] = {{"computed", tp.blade.computed},
                        {"stable", tp.blade.stable},
                        {"kind", tp.blade.kind},
                        {"max_real_1_s", tp.blade.max_real_1_s},
                        {"freq_hz", tp.blade.freq_hz},
                        {"damping_ratio", tp.blade.damping_ratio}};
    if (inflow == Inflow::Momentum) j["inflow_iterations"] = s.inflow_iterations;
    j["inflow"] = toString(inflow);
    j["mean_axial_induction"] = s.mean_axial_induction;  // annulus-area-weighted mean of v_i / V (0 without inflow)
    j["mean_induced_velocity_m_s"] = s.mean_induced_velocity;
    return j;
}

struct Common {
    std::string file, blades = "modal", trim, inflow = "none", step = toString(SimSettings().step);
    SpeedOptions speeds;
    int modes = 3, segments = 12;
    double rho = -1, pitch = 0, accuracy = 1e-6;
    bool json = false;
    CLI::Option* pitch_opt = nullptr;
    CLI::Option* rho_opt = nullptr;
};

void addCommon(CLI::App* c, Common& o, bool trim_required) {
    c->add_option("FILE", o.file, "Propeller model file (YAML)")->required()->check(CLI::ExistingFile);
    auto* t = c->add_option("--trim", o.trim, "Trim law: windmill | power | tq (parameters from the file's `operating` block)");
    if (trim_required) t->required();
    c->add_option("--blades", o.blades, "Blade model: rigid | modal | chain");
    c->add_option("--segments", o.segments, "Segments of the chain blade")->check(CLI::Range(2, 100));
    c->add_option("--modes", o.modes, "Blade modes of the modal blade")->check(CLI::Range(1, 30));
    c->add_option("--inflow", o.inflow, "Axial inflow: none (thesis strips) | momentum (annulus BEM, frozen in the time runs)");
    c->add_option("--accuracy", o.accuracy, "RK-Merson integration accuracy")->check(CLI::Range(1e-14, 1e-2));
    c->add_option("--step", o.step, "Integrator stepping: free (RK-Merson, error-controlled steps) | capped (RK-Merson, steps capped at the output interval) | bdf (SUNDIALS CVODE BDF; rigid, modal and chain blades)");
    o.rho_opt = c->add_option("--rho", o.rho, "Air density (kg/m^3); default: operating.rho of the file");
    c->add_flag("--json", o.json, "JSON summary on stdout");
}

SimSettings settingsOf(const Common& o, const PropellerDefinition& p) {
    SimSettings set;
    set.blades = parseBlades(o.blades);
    set.n_modes = o.modes;
    set.n_segments = o.segments;
    set.accuracy = o.accuracy;
    set.inflow = parseInflow(o.inflow);
    set.step = parseStepPolicy(o.step);
    set.rho = o.rho_opt->count() ? o.rho : p.operating.rho;
    if (!(set.rho >= 0)) throw InputError("command line", 0, "--rho", "air density must be >= 0", fmt::format("{:g}", set.rho));
    return set;
}

void runTrim(const Common& o) {
    const PropellerDefinition p = loadPropeller(o.file);
    const TrimLaw law = parseTrimLaw(o.trim);
    SimSettings set = settingsOf(o, p);
    if (!(set.rho > 0)) throw InputError("command line", 0, "--rho", "trim needs air: density must be > 0", fmt::format("{:g}", set.rho));
    const std::vector<double> vs = parseSpeeds(o.speeds, p.operating.v_dive, p.omega * p.tipRadius(), false);
    const std::vector<std::string> warnings = plausibilityWarnings(p, vs);
    for (const std::string& w : warnings) spdlog::warn("{}", w);
    ordered_json pts = ordered_json::array();
    const auto t0 = std::chrono::steady_clock::now();
    double pitch_guess = 0;
    for (std::size_t i = 0; i < vs.size(); ++i) {
        set.pitch_075 = pitch_guess;
        const TrimPoint tp = trimPropeller(p, set, law, p.operating, vs[i]);
        pitch_guess = tp.pitch_075;
        pts.push_back(pointJson(tp, set.inflow));
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        spdlog::info("[{}/{}] V = {:.2f} m/s: pitch {:.3f} deg, T {:.1f} N, Q {:.2f} N m, P {:.1f} kW (ETA {:.0f} s)", i + 1,
                     vs.size(), tp.v, tp.pitch_075 * kRadToDeg, tp.steady.thrust, tp.steady.torque, tp.steady.power / 1e3,
                     el / (i + 1) * (vs.size() - i - 1));
        if (!o.json)
            std::cout << fmt::format("V {:8.3f} m/s  pitch {:8.4f} deg  T {:10.2f} N  Q {:10.3f} N m  P {:10.1f} W  CT {:.4f}  "
                                     "CP {:.4f}  J {:.3f}  max|CL| {:.3f}{}{}{}{}\n",
                                     tp.v, tp.pitch_075 * kRadToDeg, tp.steady.thrust, tp.steady.torque, tp.steady.power, tp.ct,
                                     tp.cp, tp.j, tp.steady.max_abs_cl,
                                     set.inflow == Inflow::Momentum ? fmt::format("  a {:.4f}", tp.steady.mean_axial_induction) : "",
                                     tp.steady.stalled ? "  STALLED" : "", tp.converged ? "" : "  TRIM NOT CONVERGED",
                                     tp.blade.computed && !tp.blade.stable
                                         ? fmt::format("  BLADE ALONE UNSTABLE ({}, {:.2f} Hz)", tp.blade.kind, tp.blade.freq_hz)
                                         : "");
    }
    if (o.json) {
        ordered_json out;
        out["file"] = o.file;
        out["trim"] = toString(law);
        out["blades"] = toString(set.blades);
        out["rho_kg_m3"] = set.rho;
        out["omega_rad_s"] = p.omega;
        out["units"] = "SI; pitch in deg at 0.75 R; torque > 0 absorbs power";
        out["points"] = pts;
        out["warnings"] = warnings;
        bool all = true;
        for (const auto& q : pts) all = all && q["trim_converged"].get<bool>();
        out["converged"] = all;
        requireFinite(out, o.file);
        printJson(out);
    }
}

HubMotion parseHubMotion(const std::string& spec) {
    // none | pulse:DOF:AMP:WIDTH | harmonic:DOF:AMP:FREQ_HZ
    if (spec.empty() || spec == "none") return HubMotion::none();
    std::vector<std::string> parts;
    std::stringstream ss(spec);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    auto bad = [&] {
        throw InputError("command line", 0, "--hub-motion", "expected none | pulse:DOF:AMP:WIDTH_S | harmonic:DOF:AMP:FREQ_HZ "
                                                            "with DOF one of x,y,z,phi,theta,psi", spec);
    };
    if (parts.size() != 4) bad();
    int dof = -1;
    for (int i = 0; i < 6; ++i)
        if (parts[1] == kDofNames[i]) dof = i;
    if (dof < 0) bad();
    double a = 0, b = 0;
    if (!parseReal(parts[2], a) || !parseReal(parts[3], b) || !(b > 0)) bad();  // decimal, finite (no nan)
    if (parts[0] == "pulse") return HubMotion::raisedCosine(dof, a, b, 0.0);
    if (parts[0] == "harmonic") {
        std::array<double, 6> amp{}, f{}, ph{};
        amp[dof] = a;
        f[dof] = b;
        return HubMotion::harmonic(amp, f, ph);
    }
    bad();
    return HubMotion::none();
}

void runSimulate(const Common& o, double v, const std::string& motion, double t_end, double dt, const std::string& out_file,
                 bool force) {
    checkOutputFile(out_file, "--out", OutputRules{{o.file}, force},
                    [](const std::string& f) { return firstLineStartsWith(f, "# whirl simulate"); });
    const PropellerDefinition p = loadPropeller(o.file);
    SimSettings set = settingsOf(o, p);
    for (const std::string& w : plausibilityWarnings(p, {v})) spdlog::warn("{}", w);
    const HubMotion hm = parseHubMotion(motion);
    if (!(t_end > 0) || !(dt > 0) || dt > t_end)
        throw InputError("command line", 0, "--dt", "need 0 < dt <= t-end", fmt::format("dt {:g}, t-end {:g}", dt, t_end));
    limits::checkCount(std::floor(t_end / dt) + 1, limits::kMaxTimeSamples, "output samples (--t-end / --dt)", "command line", 0, "--dt");
    TrimPoint tp;
    if (!o.trim.empty()) {
        if (o.pitch_opt->count()) throw InputError("command line", 0, "--pitch", "give either --trim or --pitch");
        tp = trimPropeller(p, set, parseTrimLaw(o.trim), p.operating, v);
        tp.pitch_075 = trimmedPitch(tp);  // a trim that did not converge is an error, never a pitch to run at
    } else if (o.pitch_opt->count()) {
        tp.pitch_075 = o.pitch * kDegToRad;
    } else {
        throw InputError("command line", 0, "--trim", "give --trim LAW or --pitch DEG");
    }
    set.v = v;
    set.pitch_075 = tp.pitch_075;
    PropellerSimulation sim(p, set);
    const SteadyState ss = sim.solveSteady();
    const auto t0 = std::chrono::steady_clock::now();
    const auto samples = sim.simulate(hm, t_end, dt);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ostringstream csv;
    csv << "# whirl simulate " << version() << "\n";
    csv << "# model: " << o.file << " (hash " << hashText(p.text) << ")\n";
    csv << fmt::format("# blades: {}, modes: {}, V = {:.6g} m/s, rho = {:.6g} kg/m^3, pitch_075 = {:.6f} deg, trim: {}, "
                       "inflow: {}\n",
                       toString(set.blades), set.blades == BladeModel::Rigid ? 0 : set.n_modes, v, set.rho,
                       set.pitch_075 * kRadToDeg, o.trim.empty() ? "none" : o.trim, toString(set.inflow));
    csv << "# hub motion: " << (motion.empty() ? "none" : motion) << "; integrator: " << (set.step == StepPolicy::Bdf ? "CVODE BDF" : "RK-Merson") << ", accuracy " << set.accuracy << ", " << toString(set.step) << " steps\n";
    csv << "# frame: loads by the propeller on the hub (carrier frame, P), moments about the hub centre; rotation "
        << toString(p.rotation) << "\n";
    csv << "t,Fx,Fy,Fz,Mx,My,Mz,tip_flap,tip_lag,tip_torsion\n";
    csv << "s,N,N,N,N m,N m,N m,m,m,rad\n";
    for (const auto& s : samples) {
        csv << fmt::format("{:.9g}", s.t);
        for (double x : s.load) csv << fmt::format(",{:.12g}", x);
        for (double x : s.tip) csv << fmt::format(",{:.12g}", x);
        csv << "\n";
    }
    writeFileAtomic(out_file, csv.str());
    spdlog::info("{}: {} samples, {:.3f} s simulated in {:.2f} s wall", out_file, samples.size(), t_end, wall);
    if (o.json) {
        ordered_json j;
        j["file"] = o.file;
        j["out"] = out_file;
        j["samples"] = samples.size();
        j["pitch_075_deg"] = set.pitch_075 * kRadToDeg;
        j["steady"] = {{"thrust_n", ss.thrust}, {"torque_nm", ss.torque}, {"power_w", ss.power}};
        j["inflow"] = toString(set.inflow);
        j["mean_axial_induction"] = ss.mean_axial_induction;
        j["wall_s"] = wall;
        printJson(j);
    }
}

}  // namespace

void registerSimCommands(CLI::App& app) {
    {
        auto* c = app.add_subcommand("trim",
                                     "Trim the propeller by collective pitch at each flight speed (windmill: torque 0; power: "
                                     "P_max with its ramp; tq: constant T/q) and report pitch, T, Q, P, C_T, C_P, J, "
                                     "efficiency, max |C_L| and stall.");
        auto o = std::make_shared<Common>();
        addCommon(c, *o, true);
        addSpeedOptions(c, o->speeds);
        c->callback([o] { runTrim(*o); });
    }
    {
        auto* c = app.add_subcommand("simulate",
                                     "Time-domain run of the trimmed (or pitched) propeller under prescribed hub motion: hub loads "
                                     "and blade-1 tip deflections to CSV (header, units row).");
        auto o = std::make_shared<Common>();
        auto v = std::make_shared<double>(0);
        auto motion = std::make_shared<std::string>("none");
        auto t_end = std::make_shared<double>(0.5);
        auto dt = std::make_shared<double>(1e-3);
        auto out = std::make_shared<std::string>();
        addCommon(c, *o, false);
        o->pitch_opt = c->add_option("--pitch", o->pitch, "Blade angle at 0.75 R (deg), instead of a trim");
        c->add_option("--v", *v, "Flight speed (m/s)")->required();
        c->add_option("--hub-motion", *motion, "none | pulse:DOF:AMP:WIDTH_S | harmonic:DOF:AMP:FREQ_HZ (DOF x,y,z,phi,theta,psi)");
        c->add_option("--t-end", *t_end, "Simulated time (s)");
        c->add_option("--dt", *dt, "Output sample interval (s)");
        c->add_option("--out", *out, "CSV file to write")->required();
        auto force = std::make_shared<bool>(false);
        addForceOption(c, *force);
        c->callback([=] { runSimulate(*o, *v, *motion, *t_end, *dt, *out, *force); });
    }
}

}  // namespace whirl::app
