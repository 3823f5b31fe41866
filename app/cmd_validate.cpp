// `whirl validate [STUDY]`: the time-domain validation of the TM flutter solution (issue 6; thesis Fig. 2.7;
// SPEC §8 rung 7). The pylon (thesis Table 3.1) is read from the study's structure file, which must be the
// 2-DOF pitch/yaw pylon form of SPEC §4: diagonal mass and stiffness [theta, psi], hub modes
// theta: (0, 0, -a, 0, 1, 0), psi: (0, a, 0, 0, 0, 1); I_p,add from its first propeller attachment.
// Outputs in DIR: validate.csv (per speed and whirl mode: time-domain and TM frequency and damping ratio),
// validate.json; the acceptance of the issue (damping ratios within 0.005, frequencies within 1 %, flutter
// speeds within 2 %) is checked and reported; a failed acceptance is an error (exit 1) after the outputs.
#include <cmath>
#include <filesystem>
#include <mutex>

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "commands.hpp"
#include "study.hpp"
#include "whirl/error.hpp"
#include "whirl/io.hpp"
#include "whirl/schema.hpp"
#include "whirl/validate/pylon_validation.hpp"

namespace whirl::app {
namespace {
using nlohmann::ordered_json;
namespace fs = std::filesystem;

// the 2-DOF pylon of a structure file (strict: anything else is an input error naming the key)
sim::PylonDefinition pylonOf(const std::string& file) {
    const YAML::Node n = schema::loadYamlFile(file);
    auto need = [&](bool ok, const std::string& key, const std::string& rule) {
        if (!ok) throw InputError(file, 0, key, "whirl validate needs the 2-DOF pitch/yaw pylon of thesis Table 3.1 / Fig. 3.1: " + rule);
    };
    const YAML::Node st = n["structure"];
    need(st && st["n_modes"] && st["n_modes"].as<int>() == 2, "structure.n_modes", "two modes (theta, psi)");
    const YAML::Node M = st["mass"], K = st["stiffness"];
    need(M && M.IsSequence() && M.size() == 2 && M[0].size() == 2 && M[1].size() == 2, "structure.mass", "an inline 2x2 matrix");
    need(K && K.IsSequence() && K.size() == 2 && K[0].size() == 2 && K[1].size() == 2, "structure.stiffness", "an inline 2x2 matrix");
    need(M[0][1].as<double>() == 0 && M[1][0].as<double>() == 0, "structure.mass", "diagonal");
    need(K[0][1].as<double>() == 0 && K[1][0].as<double>() == 0, "structure.stiffness", "diagonal");
    const YAML::Node a = n["propellers"] && n["propellers"].size() > 0 ? n["propellers"][0] : YAML::Node();
    need(a && a["hub_modes"] && a["hub_modes"].size() == 6, "propellers[0].hub_modes", "inline 6x2 hub modes");
    const YAML::Node H = a["hub_modes"];
    const double arm = H[1][1].as<double>();
    const double want[6][2] = {{0, 0}, {0, arm}, {-arm, 0}, {0, 0}, {1, 0}, {0, 1}};
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 2; ++j)
            need(std::abs(H[i][j].as<double>() - want[i][j]) <= 1e-12 * std::max(1.0, arm), fmt::format("propellers[0].hub_modes[{}]", i),
                 "theta: (0, 0, -a, 0, 1, 0), psi: (0, a, 0, 0, 0, 1)");
    need(arm > 0, "propellers[0].hub_modes", "a pivot distance a > 0");
    sim::PylonDefinition p;
    p.pivot_distance = arm;
    p.i_theta = M[0][0].as<double>();
    p.i_psi = M[1][1].as<double>();
    p.k_theta = K[0][0].as<double>();
    p.k_psi = K[1][1].as<double>();
    p.added_polar_inertia = a["added_polar_inertia"] ? a["added_polar_inertia"].as<double>() : 0.0;
    return p;
}

std::string num(double x, const char* f = "{:.6g}") { return std::isfinite(x) ? fmt::format(fmt::runtime(f), x) : "nan"; }
ordered_json jnum(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); }

void runValidate(const std::string& file, const std::string& out_in, const std::vector<double>& speeds_in, int jobs, bool json,
                 bool force) {
    const Study st = loadStudy(file);
    if (!st.has_validate && speeds_in.empty())
        throw InputError(file, 0, "validate", "the study has no validate section (or give --v)");
    const std::string out = normalOutputPath(out_in.empty() ? "validate-" + st.name : out_in);
    claimOutputFolder(out, "whirl validate", "--out", OutputRules{{file, st.structure_file, st.propeller_file}, force});
    const sim::PylonDefinition pylon = pylonOf(st.structure_file);
    const sim::PropellerDefinition prop = sim::loadPropeller(st.propeller_file);
    validate::PylonValidationSettings s;
    s.sim.blades = st.validate_blades == "chain" ? sim::BladeModel::Chain : sim::BladeModel::Rigid;
    const identify::ConfigSpec& c0 = st.cases.front().config;
    s.sim.rho = c0.set.sim.rho;
    s.sim.n_segments = c0.set.sim.n_segments;
    s.sim.accuracy = c0.set.sim.accuracy;
    s.trim = c0.trim;
    s.t_end = st.validate_t_end;
    s.method_pk = st.method == "pk";
    s.steady_loads = st.steady_loads;  // the study's TM analyses' steady-load term (docs/steady-loads.md)
    s.threads = jobs;
    const std::vector<double> speeds = speeds_in.empty() ? st.validate_v : speeds_in;
    for (std::size_t i = 0; i < speeds.size(); ++i) {
        if (!(speeds[i] > 0)) throw InputError("command line", 0, "--v", "speeds must be > 0 m/s", fmt::format("{:g}", speeds[i]));
        if (i && !(speeds[i] > speeds[i - 1])) throw InputError("command line", 0, "--v", "speeds must increase");
    }
    spdlog::info("validate {}: pylon a = {:g} m, K = {:g} / {:g} N m/rad, I = {:g} / {:g} kg m^2, I_p,add = {:g} kg m^2; {} blades, "
                 "{} speeds",
                 file, pylon.pivot_distance, pylon.k_theta, pylon.k_psi, pylon.i_theta, pylon.i_psi, pylon.added_polar_inertia,
                 st.validate_blades, speeds.size());
    std::mutex mu;
    const validate::PylonValidationResult r =
        validate::validatePylon(prop, pylon, speeds, s, [&](std::size_t done, std::size_t total) {
            std::lock_guard<std::mutex> lock(mu);
            spdlog::info("validate: {}/{} speeds done", done, total);
        });
    fs::create_directories(out);
    std::string csv = fmt::format("# whirl {} validate {} (hash {}); {} blades; time domain (free pylon, Simbody) vs TM (frequency "
                                  "domain, {})\nv,mode,f_td,zeta_td,f_fd,zeta_fd,d_zeta,d_f_rel\nm/s,-,Hz,-,Hz,-,-,-\n",
                                  whirl::version(), file, st.hash, st.validate_blades, st.method);
    double dz = 0, dfr = 0;
    bool all_found = true;  // a whirl mode the fit did not find (NaN) is a failure, not a pass
    ordered_json pts = ordered_json::array();
    for (const auto& p : r.points) {
        ordered_json mj = ordered_json::array();
        for (const auto& m : p.modes) {
            const double a = std::abs(m.zeta_td - m.zeta_fd), b = std::abs(m.f_td - m.f_fd) / m.f_fd;
            if (!std::isfinite(a) || !std::isfinite(b)) all_found = false;
            else {
                dz = std::max(dz, a);
                dfr = std::max(dfr, b);
            }
            const char* name = m.direction < 0 ? "backward" : "forward";
            csv += fmt::format("{:.6g},{},{},{},{},{},{},{}\n", p.v, name, num(m.f_td), num(m.zeta_td), num(m.f_fd), num(m.zeta_fd),
                               num(a), num(b));
            mj.push_back({{"mode", name}, {"f_td_hz", jnum(m.f_td)}, {"zeta_td", jnum(m.zeta_td)}, {"f_fd_hz", jnum(m.f_fd)},
                          {"zeta_fd", jnum(m.zeta_fd)}, {"zeta_fd_without_steady_loads", jnum(m.zeta_fd_hub_fixed)}});
        }
        if (p.modes.size() < 2) all_found = false;
        pts.push_back({{"v_m_s", p.v}, {"pitch_075_deg", p.pitch_075 * 180 / M_PI}, {"modes", mj}, {"fit_residual", p.fit_residual}});
    }
    const double dv = std::abs(r.vf_time - r.vf_frequency) / r.vf_frequency;
    const bool ok_z = all_found && dz <= 0.005, ok_f = all_found && dfr <= 0.01,
               ok_v = !std::isfinite(r.vf_frequency) ? !std::isfinite(r.vf_time) : dv <= 0.02;
    writeFileAtomic(out + "/validate.csv", csv);
    ordered_json j;
    j["study"] = file;
    j["structure_file"] = st.structure_file;
    j["blades"] = st.validate_blades;
    j["pylon"] = {{"pivot_distance_m", pylon.pivot_distance}, {"k_theta_n_m_rad", pylon.k_theta}, {"k_psi_n_m_rad", pylon.k_psi},
                  {"i_theta_kg_m2", pylon.i_theta}, {"i_psi_kg_m2", pylon.i_psi}, {"added_polar_inertia_kg_m2", pylon.added_polar_inertia}};
    j["steady_loads"] = s.steady_loads;  // frequency-domain steady-load term (docs/steady-loads.md)
    j["trim"] = s.trim;
    j["points"] = pts;
    j["flutter_speed_time_domain_m_s"] = jnum(r.vf_time);
    j["flutter_speed_tm_m_s"] = jnum(r.vf_frequency);
    j["flutter_speed_tm_solver_m_s"] = jnum(r.vf_solver);
    j["acceptance"] = {{"max_abs_d_zeta", dz}, {"max_rel_d_f", dfr}, {"rel_d_flutter_speed", jnum(dv)}, {"all_modes_found", all_found},
                       {"limits", "d_zeta <= 0.005, d_f <= 1 %, flutter speed <= 2 % (Whirl acceptance limits)"},
                       {"passed", ok_z && ok_f && ok_v}};
    writeFileAtomic(out + "/validate.json", j.dump(2) + "\n");
    spdlog::info("validate: max |d zeta| {:.2e}, max |d f|/f {:.2e}, flutter speed time domain {} m/s vs TM {} m/s ({})", dz, dfr,
                 num(r.vf_time, "{:.2f}"), num(r.vf_frequency, "{:.2f}"), ok_z && ok_f && ok_v ? "passed" : "FAILED");
    if (json) printJson(j);
    else std::cout << fmt::format("flutter speed: time domain {} m/s, TM {} m/s; max |d zeta| {:.2e}, max |d f|/f {:.2e}: {}\n",
                                  num(r.vf_time, "{:.2f}"), num(r.vf_frequency, "{:.2f}"), dz, dfr, ok_z && ok_f && ok_v ? "passed" : "FAILED");
    if (!(ok_z && ok_f && ok_v)) throw Error(fmt::format("validation failed (see {}/validate.json)", out));
}

}  // namespace

void registerValidateCommand(CLI::App& app) {
    auto* c = app.add_subcommand("validate", "Time-domain validation: the free 2-DOF pylon with the propeller in Simbody vs the TM flutter "
                                             "solution at the study's validate speeds (thesis Fig. 2.7)");
    auto file = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto v = std::make_shared<std::vector<double>>();
    auto jobs = std::make_shared<int>(0);
    auto json = std::make_shared<bool>(false);
    c->add_option("STUDY", *file, "Study file (YAML, kind: study) with a validate section; default: models/study-2dof.yaml of the "
                                  "installation")
        ->check(CLI::ExistingFile);
    c->add_option("--out", *out, "Output folder (default validate-<study name>)");
    c->add_option("--v", *v, "Speeds (m/s) instead of the study's validate.speeds")->delimiter(',');
    c->add_option("--jobs", *jobs, "Speeds in parallel (0 = all cores)")->check(CLI::NonNegativeNumber);
    c->add_flag("--json", *json, "JSON on stdout");
    auto force = std::make_shared<bool>(false);
    addForceOption(c, *force);
    c->callback([=] { runValidate(file->empty() ? dataDir("models") + "/study-2dof.yaml" : *file, *out, *v, *jobs, *json, *force); });
}

}  // namespace whirl::app
