// Subcommands about model files: `modes` (blade modal analysis / Campbell data), `describe` (the model
// as Whirl understood it), `schema` (the model-file reference).
#include <iostream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "study.hpp"
#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/flutter/model_file.hpp"
#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/blade.hpp"

namespace whirl::app {
namespace {
using nlohmann::ordered_json;
using namespace whirl::sim;

// Collective pitch for a model file: from --pitch (blade angle at 0.75 R, deg) or the propeller's nominal
// pitch; a standalone blade uses collective 0 (blade angle = twist).
double collectiveOf(const ModelFile& mf, const std::optional<double>& pitch_deg, double& pitch075) {
    const double r75 = 0.75 * mf.blade.tipRadius();
    if (pitch_deg) pitch075 = *pitch_deg * kDegToRad;
    else if (mf.propeller) pitch075 = mf.propeller->nominal_pitch_075;
    else pitch075 = mf.blade.twistAt(r75);
    return pitch075 - mf.blade.twistAt(r75);
}

ordered_json bladeSummary(const BladeDefinition& b, double collective) {
    const BladeMassProperties mp = bladeMassProperties(b, collective);
    ordered_json j;
    j["mass_kg"] = mp.mass;
    j["cg_radius_m"] = mp.first_moment / mp.mass;
    j["polar_inertia_kg_m2"] = mp.inertia_B[2][2];
    j["root_radius_m"] = b.rootRadius();
    j["tip_radius_m"] = b.tipRadius();
    j["length_m"] = b.length();
    j["n_stations"] = b.stations.size();
    j["n_elements"] = b.n_elements;
    j["k_scale"] = b.k_scale;
    j["m_scale"] = b.m_scale;
    j["damping_ratio"] = b.damping_ratio;
    return j;
}

ordered_json mat3Json(const Mat3& m) {
    ordered_json j = ordered_json::array();
    for (const auto& r : m) j.push_back({r[0], r[1], r[2]});
    return j;
}
ordered_json mat6Json(const Mat6& m) {
    ordered_json j = ordered_json::array();
    for (const auto& r : m) j.push_back(ordered_json(std::vector<double>(r.begin(), r.end())));
    return j;
}

void runModes(const std::string& file, const std::vector<double>& omegas_in, int n_modes,
              const std::optional<double>& pitch_deg, bool json) {
    const ModelFile mf = loadModelFile(file);
    std::vector<double> omegas = omegas_in;
    if (omegas.empty()) omegas.push_back(mf.propeller ? mf.propeller->omega : 0.0);
    for (double w : omegas)
        if (!(w >= 0)) throw InputError("command line", 0, "--omega", "must be >= 0 rad/s", fmt::format("{:g}", w));
    double pitch075 = 0;
    const double coll = collectiveOf(mf, pitch_deg, pitch075);
    spdlog::info("{}: blade {} elements, {} stations, k_scale {}, m_scale {}, pitch at 0.75R {:.2f} deg", file,
                 mf.blade.n_elements, mf.blade.stations.size(), mf.blade.k_scale, mf.blade.m_scale, pitch075 * kRadToDeg);
    const BeamModel beam(discretiseBlade(mf.blade, coll));
    ordered_json out;
    out["file"] = file;
    out["units"] = {{"frequency", "Hz"}, {"omega", "rad/s"}};
    out["frame"] = kFrameS;
    out["pitch_075_deg"] = pitch075 * kRadToDeg;
    ordered_json camp = ordered_json::array();
    for (double w : omegas) {
        const ModalAnalysis ma = analyseModes(beam, w, n_modes, mf.blade.damping_ratio);
        ordered_json modes = ordered_json::array();
        int k = 1;
        for (const auto& m : ma.modes) {
            modes.push_back({{"n", k++},
                             {"freq_hz", m.freq_hz},
                             {"kind", m.kind},
                             {"damping_ratio", m.damping_ratio},
                             {"energy", {{"flap", m.energy.flap}, {"lag", m.energy.lag}, {"torsion", m.energy.torsion}, {"axial", m.energy.axial}}}});
        }
        camp.push_back({{"omega_rad_s", w}, {"rpm", w * 60 / (2 * kPi)}, {"modes", modes}});
        if (!json) {
            std::cout << fmt::format("Omega = {:.4g} rad/s ({:.1f} rpm, 1P = {:.3f} Hz)\n", w, w * 60 / (2 * kPi), w / (2 * kPi));
            for (std::size_t i = 0; i < ma.modes.size(); ++i) {
                const auto& m = ma.modes[i];
                std::cout << fmt::format("  {:2d}  {:10.4f} Hz  {:<8}  zeta {:.4f}   ({:.2f}P)\n", i + 1, m.freq_hz, m.kind,
                                         m.damping_ratio, w > 0 ? m.freq_hz / (w / (2 * kPi)) : 0.0);
            }
        }
    }
    out["campbell"] = camp;
    out["blade"] = bladeSummary(mf.blade, coll);
    if (json) printJson(out);
}

void runDescribe(const std::string& file, const std::optional<double>& pitch_deg, bool json) {
    const ModelFile mf = loadModelFile(file);
    double pitch075 = 0;
    const double coll = collectiveOf(mf, pitch_deg, pitch075);
    const BladeDefinition& b = mf.blade;
    ordered_json out;
    out["file"] = file;
    out["kind"] = mf.kind;
    out["name"] = mf.name;
    out["units"] = kUnitSystem;
    out["frames"] = {{"P", kFrameP}, {"B", kFrameB}, {"S", kFrameS}};
    out["pitch_075_deg"] = pitch075 * kRadToDeg;
    out["collective_deg"] = coll * kRadToDeg;
    ordered_json blade = bladeSummary(b, coll);
    ordered_json st = ordered_json::array();
    for (const auto& s : b.stations) {
        ordered_json j;
        j["r_m"] = s.r;
        j["chord_m"] = s.chord;
        j["twist_deg"] = s.twist * kRadToDeg;
        j["thickness"] = s.thickness ? ordered_json(*s.thickness) : ordered_json(nullptr);
        j["pitch_axis"] = s.pitch_axis;
        j["full_stiffness_matrix"] = s.full_stiffness;
        j["full_mass_matrix"] = s.full_mass;
        // properties as used (unscaled reference description)
        j["EA_n"] = s.stiffness[0][0];
        j["GA_lag_n"] = s.stiffness[1][1];
        j["GA_flap_n"] = s.stiffness[2][2];
        j["GJ_n_m2"] = s.stiffness[3][3];
        j["EI_flap_n_m2"] = s.stiffness[4][4];
        j["EI_lag_n_m2"] = s.stiffness[5][5];
        j["mass_kg_m"] = s.mass6[0][0];
        j["stiffness_matrix_S"] = mat6Json(s.stiffness);
        j["mass_matrix_S"] = mat6Json(s.mass6);
        j["line"] = s.line;
        st.push_back(j);
    }
    blade["stations"] = st;
    const BladeMesh mesh = discretiseBlade(b, coll);
    const BeamModel beam(mesh);
    ordered_json fe;
    fe["element"] = "two-node exact-flexibility Timoshenko beam, consistent mass, root clamped";
    fe["n_nodes"] = mesh.node_r.size();
    fe["n_elements"] = mesh.elements.size();
    fe["mass_kg"] = beam.discretisedMass();
    ordered_json nodes = ordered_json::array();
    for (std::size_t i = 0; i < mesh.node_r.size(); ++i)
        nodes.push_back({{"r_m", mesh.node_r[i]}, {"beta_deg", mesh.node_beta[i] * kRadToDeg}});
    fe["nodes"] = nodes;
    ordered_json els = ordered_json::array();
    for (const auto& e : mesh.elements) {
        ordered_json j;
        j["r1_m"] = e.x1;
        j["r2_m"] = e.x2;
        j["beta_deg"] = e.beta * kRadToDeg;
        j["mass_kg_m"] = e.mass_B.m;
        j["cg_B_m"] = {e.mass_B.cg[0], e.mass_B.cg[1], e.mass_B.cg[2]};
        j["stiffness_matrix_B"] = mat6Json(e.stiffness_B);
        els.push_back(j);
    }
    fe["elements"] = els;
    blade["fe"] = fe;
    out["blade"] = blade;
    if (mf.propeller) {
        const PropellerDefinition& p = *mf.propeller;
        const PropellerMassProperties pm = propellerMassProperties(p, coll);
        ordered_json pj;
        pj["n_blades"] = p.n_blades;
        pj["rotation"] = toString(p.rotation);
        pj["omega_rad_s"] = p.omega;
        pj["rpm"] = p.omega * 60 / (2 * kPi);
        pj["tip_radius_m"] = p.tipRadius();
        pj["diameter_m"] = 2 * p.tipRadius();
        pj["hub_radius_m"] = b.rootRadius();
        pj["blade_mass_kg"] = pm.blade_mass;
        pj["mass_kg"] = pm.total_mass;
        pj["blades_polar_inertia_kg_m2"] = pm.blades_polar;
        pj["blades_transverse_inertia_kg_m2"] = pm.blades_transverse;
        pj["polar_inertia_compensation_kg_m2"] = pm.polar_compensation;
        pj["extra_polar_inertia_kg_m2"] = p.extra_polar_inertia;
        pj["hub"] = {{"mass_kg", p.hub.mass}, {"polar_inertia_kg_m2", p.hub.polar_inertia}, {"transverse_inertia_kg_m2", p.hub.transverse_inertia}};
        pj["inertia_P_kg_m2"] = mat3Json(pm.inertia_P);
        out["propeller"] = pj;
        ordered_json aj;
        aj["n_strips"] = p.aero.n_strips;
        aj["cl_alpha_per_rad"] = p.aero.cl_alpha;
        aj["cl_max"] = p.aero.cl_max;
        aj["cd_min"] = p.aero.cd_min;
        ordered_json strips = ordered_json::array();
        for (const auto& s : aeroStrips(b, p.aero.n_strips))
            strips.push_back({{"r_m", s.r}, {"width_m", s.width}, {"chord_m", s.chord}, {"twist_deg", s.twist * kRadToDeg},
                              {"beta_deg", (coll + s.twist) * kRadToDeg}, {"ac_offset_m", s.ac_offset}});
        aj["strips"] = strips;
        out["aero"] = aj;
    }
    if (json) {
        printJson(out);
        return;
    }
    std::cout << fmt::format("{} ({}: {})\n", file, mf.kind, mf.name);
    std::cout << fmt::format("blade: r = {:.4g} .. {:.4g} m, {} stations, {} elements, mass {:.4f} kg (FE {:.4f} kg), "
                             "polar inertia {:.4f} kg m^2, k_scale {}, m_scale {}\n",
                             b.rootRadius(), b.tipRadius(), b.stations.size(), b.n_elements, blade["mass_kg"].get<double>(),
                             beam.discretisedMass(), blade["polar_inertia_kg_m2"].get<double>(), b.k_scale, b.m_scale);
    if (mf.propeller) {
        const auto& pj = out["propeller"];
        std::cout << fmt::format("propeller: {} blades, D = {:.4g} m, Omega = {:.4g} rad/s, rotation {}, mass {:.4f} kg, "
                                 "blades I_x = {:.4f}, I_y = {:.4f} kg m^2\n",
                                 pj["n_blades"].get<int>(), pj["diameter_m"].get<double>(), pj["omega_rad_s"].get<double>(),
                                 pj["rotation"].get<std::string>(), pj["mass_kg"].get<double>(),
                                 pj["blades_polar_inertia_kg_m2"].get<double>(), pj["blades_transverse_inertia_kg_m2"].get<double>());
    }
    std::cout << "(use --json for the full description: stations, FE nodes/elements, aerodynamic strips)\n";
}

}  // namespace

void registerModelCommands(CLI::App& app) {
    {
        auto* c = app.add_subcommand("modes",
                                     "Blade modal analysis in the rotating frame (Timoshenko FE with centrifugal stiffening, "
                                     "spin softening and Coriolis): frequencies (Hz), kinds and damping ratios for each Omega; "
                                     "a list of Omega gives Campbell data (scripts/plot_campbell.py plots it).");
        auto file = std::make_shared<std::string>();
        auto omegas = std::make_shared<std::vector<double>>();
        auto n = std::make_shared<int>(6);
        auto pitch = std::make_shared<double>(0);
        auto json = std::make_shared<bool>(false);
        c->add_option("FILE", *file, "Propeller or blade model file (YAML)")->required()->check(CLI::ExistingFile);
        c->add_option("--omega", *omegas, "Rotational speeds (rad/s), comma separated; default: the propeller's Omega (blade file: 0)")
            ->delimiter(',');
        c->add_option("--modes", *n, "Number of modes per speed")->check(CLI::Range(1, 200));
        auto* po = c->add_option("--pitch", *pitch, "Blade angle at 0.75 R (deg); default: the propeller's nominal_pitch_075");
        c->add_flag("--json", *json, "JSON summary on stdout");
        c->callback([=] { runModes(*file, *omegas, *n, po->count() ? std::optional<double>(*pitch) : std::nullopt, *json); });
    }
    {
        auto* c = app.add_subcommand("describe",
                                     "The model as Whirl understood it: reference stations, the discretised FE nodes/elements, "
                                     "aerodynamic strips, masses and inertias, units and frames (--json: stable keys, see README).");
        auto file = std::make_shared<std::string>();
        auto pitch = std::make_shared<double>(0);
        auto json = std::make_shared<bool>(false);
        c->add_option("FILE", *file, "Propeller or blade model file (YAML)")->required()->check(CLI::ExistingFile);
        auto* po = c->add_option("--pitch", *pitch, "Blade angle at 0.75 R (deg); default: the propeller's nominal_pitch_075");
        c->add_flag("--json", *json, "JSON description on stdout");
        c->callback([=] { runDescribe(*file, po->count() ? std::optional<double>(*pitch) : std::nullopt, *json); });
    }
    {
        auto* c = app.add_subcommand("schema", "Print the model-file reference (every key with type, unit, default, range).");
        auto md = std::make_shared<bool>(false);
        c->add_flag("--markdown", *md, "Markdown (as docs/model-files.md)");
        c->callback([=] {
            std::vector<const schema::Schema*> all = modelFileSchemas();
            for (const auto* s : flutter::flutterFileSchemas()) all.push_back(s);  // kind: modal (flutter/)
            all.push_back(&studyFileSchema());                                     // kind: study (app/study.hpp)
            std::cout << (*md ? schema::toMarkdown(all, "Whirl model files") : schema::toText(all));
        });
    }
}

}  // namespace whirl::app
