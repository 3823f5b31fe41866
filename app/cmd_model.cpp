// Subcommands about model files: `modes` (blade modal analysis / Campbell data; airframe free-free modes and
// the export of a modal model), `describe` (the model as Whirl understood it), `schema` (the model-file
// reference). Both `modes` and `describe` dispatch on the file's `kind` (airframe or propeller / blade).
#include <iostream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "study.hpp"
#include "whirl/airframe/airframe_file.hpp"
#include "whirl/airframe/classify.hpp"
#include "whirl/airframe/export.hpp"
#include "whirl/schema.hpp"
#include "whirl/airframe/modal.hpp"
#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/inputs/model_file.hpp"
#include "whirl/io.hpp"
#include "whirl/limits.hpp"
#include "whirl/propeller/mass_properties.hpp"
#include "whirl/propeller/model_file.hpp"
#include "whirl/propeller/model_schema.hpp"
#include "whirl/schema_doc.hpp"
#include "whirl/sim/beam_fe.hpp"
#include "whirl/sim/blade_mesh.hpp"

namespace whirl::app {
namespace {
using nlohmann::ordered_json;
using namespace whirl::propeller;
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
    limits::checkCount(static_cast<double>(omegas_in.size()), limits::kMaxRotorSpeeds, "rotational speeds", "command line", 0, "--omega");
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


// ---------------------------------------------------------------------------------------------------------
// kind: airframe

struct AirframeAnalysis {
    airframe::AirframeFile af;
    airframe::ModalResult modes;
    std::vector<airframe::ModeInfo> info;
};

AirframeAnalysis analyseAirframe(const std::string& file, const std::optional<int>& n_modes) {
    AirframeAnalysis a{airframe::loadAirframeFile(file), {}, {}};
    airframe::ModalOptions o;
    o.n_modes = n_modes ? *n_modes : a.af.n_modes;
    o.shift_hz = a.af.shift_hz;
    spdlog::info("{}: airframe '{}', {} nodes, {} beams, {} masses, {} springs, {} rigid links; solving {} modes", file,
                 a.af.name, a.af.model.nodes.size(), a.af.model.beams.size(), a.af.model.masses.size(),
                 a.af.model.springs.size(), a.af.model.links.size(), o.n_modes);
    a.modes = airframe::solveModes(a.af.model, o);
    a.info = airframe::classifyModes(a.af.model, a.modes);
    return a;
}

ordered_json airframeModesJson(const AirframeAnalysis& a) {
    ordered_json modes = ordered_json::array();
    for (std::size_t k = 0; k < a.info.size(); ++k) {
        const airframe::ModeInfo& m = a.info[k];
        ordered_json j;
        j["n"] = m.mode + 1;  // 1-based, as NASTRAN and Table A.1 number modes
        j["freq_hz"] = m.frequency_hz;
        j["eigenvalue_rad2_s2"] = a.modes.eigenvalue(static_cast<Eigen::Index>(k));
        j["rigid"] = m.rigid;
        j["kind"] = m.kind;
        j["dominant_group"] = m.dominant_group;
        j["dominant_fraction"] = m.dominant_fraction;
        j["motion"] = airframe::toString(m.motion);
        j["symmetry"] = airframe::toString(m.symmetry);
        j["symmetry_index"] = m.symmetry_index;
        j["kinetic_energy"] = m.kinetic_energy;
        j["strain_energy"] = m.strain_energy;
        modes.push_back(j);
    }
    return modes;
}

void printAirframeModes(const AirframeAnalysis& a) {
    for (const auto& m : a.info)
        std::cout << fmt::format("  {:3d}  {:10.4f} Hz  {}\n", m.mode + 1, m.frequency_hz, m.rigid ? std::string("rigid body") : m.kind);
}

void runAirframeModes(const std::string& file, const std::optional<int>& n_modes, const std::string& outdir, bool json, bool force) {
    std::unique_ptr<StagedOutputDir> od;
    if (!outdir.empty())  // checked before computing
        od = std::make_unique<StagedOutputDir>(outdir, "whirl modes", "--out", OutputRules{{file}, force});
    const AirframeAnalysis a = analyseAirframe(file, n_modes);
    ordered_json out;
    out["file"] = file;
    out["kind"] = "airframe";
    out["name"] = a.af.name;
    out["file_units"] = a.af.units;
    out["units"] = {{"frequency", "Hz"}, {"eigenvalue", "rad^2/s^2"}, {"shapes", "SI, mass-normalised"}};
    out["n_modes"] = a.info.size();
    out["n_rigid"] = a.modes.rigidModeCount();
    out["modes"] = airframeModesJson(a);
    if (od) {
        const airframe::ExportedFiles f = airframe::exportModalModel(a.af, a.modes, a.info, od->staging(), outdir);
        od->commit();
        const auto final = [&](const std::string& p) { return (std::filesystem::path(outdir) / std::filesystem::path(p).filename()).string(); };
        out["exported"] = {{"modal_yaml", final(f.modal_yaml)}, {"op4", final(f.op4)}, {"punch", final(f.punch)}, {"bdf", final(f.bdf)},
                           {"nastran_yaml", final(f.nastran_yaml)}, {"geometry", final(f.geometry)},
                           {"nastran_units", a.af.units}};
        spdlog::info("exported the modal model to {} (modal.yaml, airframe_geometry.json: SI; model.op4, modes.pch, grids.bdf, "
                     "modal-nastran.yaml: {})",
                     outdir, a.af.units);
    }
    if (json) {
        printJson(out);
        return;
    }
    std::cout << fmt::format("{} (airframe: {}), {} modes, {} rigid-body\n", file, a.af.name, a.info.size(), a.modes.rigidModeCount());
    printAirframeModes(a);
}

void runAirframeDescribe(const std::string& file, bool json) {
    const AirframeAnalysis a = analyseAirframe(file, std::nullopt);
    const airframe::Model& m = a.af.model;
    // total mass and centre of mass from the assembled mass matrix (rigid translations of every node)
    const airframe::AssembledMatrices am = airframe::assemble(m);
    const Eigen::Index nd = static_cast<Eigen::Index>(m.nodes.size());
    double mass = 0.0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    {
        Eigen::VectorXd ux = Eigen::VectorXd::Zero(6 * nd), rz = Eigen::VectorXd::Zero(6 * nd), ry = Eigen::VectorXd::Zero(6 * nd),
                        uz = Eigen::VectorXd::Zero(6 * nd);
        for (Eigen::Index i = 0; i < nd; ++i) {
            const auto& x = m.nodes[static_cast<std::size_t>(i)].x_m;
            ux(6 * i) = 1.0;
            uz(6 * i + 2) = 1.0;
            // rotation about z through the origin: u = (-y, x, 0); about y: u = (z, 0, -x)
            rz(6 * i) = -x[1], rz(6 * i + 1) = x[0], rz(6 * i + 5) = 1.0;
            ry(6 * i) = x[2], ry(6 * i + 2) = -x[0], ry(6 * i + 4) = 1.0;
        }
        mass = ux.dot(am.M * ux);
        // m x_cg = (u_z)^T M (rotation about y gives -x in z) ...: first moments from the coupling terms
        first(0) = -uz.dot(am.M * ry);
        first(1) = ux.dot(am.M * rz) * -1.0;
        first(2) = ux.dot(am.M * ry);
    }
    std::map<std::string, int> groups;
    for (const auto& b : m.beams) ++groups[b.group];
    for (const auto& c : m.masses) ++groups[c.group];
    for (const auto& s : m.springs) ++groups[s.group];
    ordered_json out;
    out["file"] = file;
    out["kind"] = "airframe";
    out["name"] = a.af.name;
    out["description"] = a.af.description;
    out["file_units"] = a.af.units;
    out["units"] = kUnitSystem;
    out["frame"] = "basic frame of the file (right-handed; mirror symmetry about its x-z plane)";
    out["counts"] = {{"nodes", m.nodes.size()}, {"beams", m.beams.size()}, {"masses", m.masses.size()}, {"springs", m.springs.size()},
                     {"rigid_links", m.links.size()}, {"constraints", m.constraints.size()}};
    out["elements_per_group"] = groups;
    out["mass_kg"] = mass;
    out["cg_m"] = {first(0) / mass, first(1) / mass, first(2) / mass};
    ordered_json props = ordered_json::array();
    for (const auto& p : a.af.propellers)
        props.push_back({{"name", p.name}, {"node", p.node}, {"node_axes", mat3Json(p.node_axes)}, {"propeller_file", p.propeller_path},
                         {"line", p.line}});
    out["propellers"] = props;
    out["n_modes"] = a.info.size();
    out["n_rigid"] = a.modes.rigidModeCount();
    out["modes"] = airframeModesJson(a);
    if (json) {
        printJson(out);
        return;
    }
    std::cout << fmt::format("{} (airframe: {}; file units {}, SI inside)\n", file, a.af.name, a.af.units);
    std::cout << fmt::format("{} nodes, {} beams, {} masses, {} springs, {} rigid links, {} constraints; mass {:.2f} kg, "
                             "centre of mass ({:.4f}, {:.4f}, {:.4f}) m\n",
                             m.nodes.size(), m.beams.size(), m.masses.size(), m.springs.size(), m.links.size(), m.constraints.size(),
                             mass, first(0) / mass, first(1) / mass, first(2) / mass);
    for (const auto& p : a.af.propellers) std::cout << fmt::format("propeller {} at node {} ({})\n", p.name, p.node, p.propeller_path);
    std::cout << fmt::format("{} modes ({} rigid-body):\n", a.info.size(), a.modes.rigidModeCount());
    printAirframeModes(a);
    std::cout << "(use --json for energies per group, symmetry indices and the model summary)\n";
}

}  // namespace

std::string exportAirframeStructure(const std::string& file, const std::string& dir) {
    if (!airframe::isAirframeFile(file)) return "";
    const AirframeAnalysis a = analyseAirframe(file, std::nullopt);
    std::filesystem::create_directories(dir);
    const airframe::ExportedFiles f = airframe::exportModalModel(a.af, a.modes, a.info, dir, dir);
    // the NASTRAN-format model carries the airframe aerodynamics (its splines and strip lines name the GRID IDs) when
    // the airframe file names an aero_file (checked to hold an `aero:` map when the file was read)
    const bool aero = !f.nastran_yaml.empty() && !a.af.aero_file.empty();
    const std::string& modal = aero ? f.nastran_yaml : f.modal_yaml;
    spdlog::info("{}: modal model of the airframe exported to {} ({} modes{})", file, modal, a.info.size(),
                 aero ? ", with its airframe aerodynamics" : "");
    return modal;
}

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
        auto out = std::make_shared<std::string>();
        c->add_option("FILE", *file, "Propeller, blade or airframe model file (YAML)")->required()->check(CLI::ExistingFile);
        auto* oo = c->add_option("--omega", *omegas, "Rotational speeds (rad/s), comma separated; default: the propeller's Omega (blade file: 0)")
            ->delimiter(',');
        auto* no = c->add_option("--modes", *n, "Number of modes per speed (airframe: modes kept, rigid included; default: the file's `modes`)")
                       ->check(CLI::Range(1, 5000));
        auto* po = c->add_option("--pitch", *pitch, "Blade angle at 0.75 R (deg); default: the propeller's nominal_pitch_075");
        c->add_option("--out", *out, "Airframe only: export the modal model into this folder: modal.yaml (inline, SI) for `whirl "
                                     "flutter`; model.op4, modes.pch, grids.bdf (NASTRAN, the file's units) and modal-nastran.yaml "
                                     "reading them; airframe_geometry.json (nodes, elements, mode translations, SI) for "
                                     "scripts/plot_modeshape.py");
        c->add_flag("--json", *json, "JSON summary on stdout");
        auto force = std::make_shared<bool>(false);
        auto* fo = addForceOption(c, *force);
        c->callback([=] {
            if (airframe::isAirframeFile(*file)) {
                if (oo->count() || po->count())
                    throw InputError("command line", 0, oo->count() ? "--omega" : "--pitch", "not used for an airframe file");
                runAirframeModes(*file, no->count() ? std::optional<int>(*n) : std::nullopt, *out, *json, *force);
                return;
            }
            if (!out->empty() || fo->count())
                throw InputError("command line", 0, out->empty() ? "--force" : "--out", "only for airframe files (kind: airframe)");
            if (*n > 200) throw InputError("command line", 0, "--modes", "must be in [1, 200] for a blade", std::to_string(*n));
            runModes(*file, *omegas, *n, po->count() ? std::optional<double>(*pitch) : std::nullopt, *json);
        });
    }
    {
        auto* c = app.add_subcommand("describe",
                                     "The model as Whirl understood it: reference stations, the discretised FE nodes/elements, "
                                     "aerodynamic strips, masses and inertias, units and frames (--json: stable keys, see README).");
        auto file = std::make_shared<std::string>();
        auto pitch = std::make_shared<double>(0);
        auto json = std::make_shared<bool>(false);
        c->add_option("FILE", *file, "Propeller, blade or airframe model file (YAML)")->required()->check(CLI::ExistingFile);
        auto* po = c->add_option("--pitch", *pitch, "Blade angle at 0.75 R (deg); default: the propeller's nominal_pitch_075");
        c->add_flag("--json", *json, "JSON description on stdout");
        c->callback([=] {
            if (airframe::isAirframeFile(*file)) {
                if (po->count()) throw InputError("command line", 0, "--pitch", "not used for an airframe file");
                runAirframeDescribe(*file, *json);
                return;
            }
            runDescribe(*file, po->count() ? std::optional<double>(*pitch) : std::nullopt, *json);
        });
    }
    {
        auto* c = app.add_subcommand("schema", "Print the model-file reference (every key with type, unit, default, range).");
        auto md = std::make_shared<bool>(false);
        c->add_flag("--markdown", *md, "Markdown (as docs/model-files.md)");
        c->callback([=] {
            std::vector<const schema::Schema*> all = modelFileSchemas();
            for (const auto* s : flutter::flutterFileSchemas()) all.push_back(s);  // kind: modal (inputs/)
            for (const auto* s : airframe::airframeFileSchemas()) all.push_back(s);  // kind: airframe (airframe/)
            all.push_back(&studyFileSchema());                                     // kind: study (app/study.hpp)
            std::cout << (*md ? schema::toMarkdown(all, "Whirl model files") : schema::toText(all));
        });
    }
}

}  // namespace whirl::app
