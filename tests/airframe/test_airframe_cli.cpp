// `whirl modes` / `whirl describe` on an airframe file (models/aircraft/generic-twin.yaml), run as the real
// binary: 50 modes with 6 rigid-body modes near 0 Hz (free-free aircraft), kinds per mode; `--out` exports the
// modal model (modal.yaml, model.op4, modes.pch, grids.bdf); bad airframe files exit 2 naming file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "../cli/cli_run.hpp"

using whirl::clitest::kSource;
using whirl::clitest::readFile;
using whirl::clitest::runWhirl;
using whirl::clitest::TempDir;
using whirl::clitest::writeFile;
namespace fs = std::filesystem;

namespace {
const std::string kAircraft = kSource + "/models/aircraft/generic-twin.yaml";
}

TEST(AirframeCli, ModesJsonHas50ModesSixRigidAndKinds) {
    TempDir tmp;
    const auto r = runWhirl({"modes", kAircraft, "--json"}, tmp.path());
    ASSERT_EQ(r.code, 0) << r;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["kind"], "airframe");
    ASSERT_EQ(j["modes"].size(), 50u);
    EXPECT_EQ(j["n_rigid"], 6);
    std::set<std::string> groups;
    double last = -1.0;
    for (std::size_t k = 0; k < 50; ++k) {
        const auto& m = j["modes"][k];
        const double f = m["freq_hz"].get<double>();
        if (k < 6) {
            EXPECT_LT(std::abs(f), 1e-2) << "mode " << k + 1;
            EXPECT_TRUE(m["rigid"].get<bool>());
        } else {
            EXPECT_GT(f, 1.0) << "mode " << k + 1;
            EXPECT_FALSE(m["rigid"].get<bool>());
            EXPECT_GE(f, last);
            groups.insert(m["dominant_group"].get<std::string>());
            EXPECT_FALSE(m["kind"].get<std::string>().empty());
            const std::string sym = m["symmetry"];
            EXPECT_TRUE(sym == "symmetric" || sym == "antisymmetric") << "mode " << k + 1 << ": " << sym;
        }
        last = f;
    }
    for (const char* g : {"wing", "fuselage", "engine", "htp", "aileron"}) EXPECT_TRUE(groups.count(g)) << g;
    // the first elastic mode pair of Table A.1's kind and order: antisymmetric fuselage roll/yaw against the wing,
    // then the symmetric wing bending
    EXPECT_EQ(j["modes"][6]["n"], 7);
    EXPECT_EQ(j["modes"][6]["symmetry"], "antisymmetric");
    EXPECT_EQ(j["modes"][6]["dominant_group"], "fuselage");
    EXPECT_NE(j["modes"][7]["kind"].get<std::string>().find("wing symmetric out-of-plane bending"), std::string::npos)
        << j["modes"][7]["kind"];
}

TEST(AirframeCli, DescribeShowsTheModelAndItsModes) {
    TempDir tmp;
    const auto r = runWhirl({"describe", kAircraft, "--json"}, tmp.path());
    ASSERT_EQ(r.code, 0) << r;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["file_units"], "t-mm-s");
    EXPECT_GT(j["mass_kg"].get<double>(), 6000.0);
    EXPECT_NEAR(j["cg_m"][1].get<double>(), 0.0, 1e-9);  // symmetric
    EXPECT_EQ(j["propellers"].size(), 2u);
    EXPECT_EQ(j["modes"].size(), 50u);
    const auto t = runWhirl({"describe", kAircraft}, tmp.path());
    ASSERT_EQ(t.code, 0) << t;
    EXPECT_NE(t.out.find("wing symmetric out-of-plane bending"), std::string::npos) << t;
}

TEST(AirframeCli, OutExportsTheModalModelFiles) {
    TempDir tmp;
    const fs::path out = tmp.path() / "export";
    const auto r = runWhirl({"modes", kAircraft, "--out", out.string(), "--modes", "20", "--json"}, tmp.path());
    ASSERT_EQ(r.code, 0) << r;
    for (const char* f : {"modal.yaml", "model.op4", "modes.pch", "grids.bdf"}) EXPECT_TRUE(fs::exists(out / f)) << f;
    const std::string yaml = readFile(out / "modal.yaml");
    EXPECT_NE(yaml.find("kind: modal"), std::string::npos);
    EXPECT_NE(yaml.find("n_modes: 14"), std::string::npos);  // the elastic modes 7-20
    EXPECT_NE(yaml.find("model: hr"), std::string::npos);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["exported"]["nastran_units"], "t-mm-s");
    // both exported modal files run in `whirl flutter` (the propellers: ../propeller.yaml resolved from the copy)
    for (const char* f : {"modal.yaml", "modal-nastran.yaml"}) {
        const auto fl = runWhirl({"flutter", (out / f).string(), "--out", (tmp.path() / (std::string("fl-") + f)).string(),
                                  "--v-range", "20:200:10", "--json"},
                                 tmp.path());
        ASSERT_EQ(fl.code, 0) << f << "\n" << fl;
        const auto fj = nlohmann::json::parse(fl.out);
        EXPECT_EQ(fj["n_modes"], 14) << f;
        EXPECT_EQ(fj["propellers"].size(), 2u) << f;
        // the export is consistent: KHH_jj / MHH_jj = the punch eigenvalues (checked on reading), and neither the GRID
        // coordinates nor the rigid-body mass of the exported t-mm-s files look like another unit system
        ASSERT_TRUE(fj.contains("model_warnings")) << f;
        EXPECT_TRUE(fj["model_warnings"].empty()) << f << ": " << fj["model_warnings"].dump();
    }
}

// airframe_geometry.json of the export against two other outputs: the node and element counts of `whirl describe`,
// the hub modes that modal.yaml gives the flutter solver (same modes, same numbering: model_mode j is column j),
// and mechanics: each rigid-body mode is a rigid motion t + theta x r of the nodes, no elastic mode is one.
TEST(AirframeCli, GeometryFileMatchesTheModalModelAndRigidModesAreRigidMotions) {
    TempDir tmp;
    const fs::path out = tmp.path() / "export";
    const auto r = runWhirl({"modes", kAircraft, "--out", out.string(), "--modes", "20", "--json"}, tmp.path());
    ASSERT_EQ(r.code, 0) << r;
    ASSERT_EQ(nlohmann::json::parse(r.out)["exported"]["geometry"], (out / "airframe_geometry.json").string());
    const auto g = nlohmann::json::parse(readFile(out / "airframe_geometry.json"));
    const auto d = runWhirl({"describe", kAircraft, "--json"}, tmp.path());
    ASSERT_EQ(d.code, 0) << d;
    const auto dj = nlohmann::json::parse(d.out);
    ASSERT_EQ(g["nodes"].size(), dj["counts"]["nodes"].get<std::size_t>());
    std::size_t beams = 0;
    std::set<int> node_ids;
    for (const auto& n : g["nodes"]) node_ids.insert(n["id"].get<int>());
    for (const auto& e : g["elements"]) {
        beams += e["kind"] == "beam";
        for (int k = 0; k < 2; ++k) EXPECT_TRUE(node_ids.count(e["nodes"][k].get<int>())) << e;
    }
    EXPECT_EQ(beams, dj["counts"]["beams"].get<std::size_t>());
    EXPECT_EQ(g["units"]["x_m"], "m");
    ASSERT_EQ(g["modes"].size(), 20u);
    ASSERT_EQ(g["n_rigid"], 6);
    // the hub modes of modal.yaml (rows x, y, z of the basic axes; column j = model_mode j + 1)
    const YAML::Node y = YAML::LoadFile((out / "modal.yaml").string());
    ASSERT_EQ(y["propellers"].size(), g["propellers"].size());
    std::map<int, std::size_t> row;
    for (std::size_t i = 0; i < g["nodes"].size(); ++i) row[g["nodes"][i]["id"].get<int>()] = i;
    for (std::size_t p = 0; p < g["propellers"].size(); ++p) {
        const int node = g["propellers"][p]["node"].get<int>();
        ASSERT_EQ(y["propellers"][p]["name"].as<std::string>(), g["propellers"][p]["name"].get<std::string>());
        const YAML::Node hub = y["propellers"][p]["hub_modes"];
        int compared = 0;
        for (const auto& m : g["modes"]) {
            if (m["model_mode"].is_null()) continue;
            const int j = m["model_mode"].get<int>();
            EXPECT_EQ(m["mode"].get<int>(), j + 6);
            for (int c = 0; c < 3; ++c) {
                const double a = m["translations_m"][row.at(node)][c].get<double>();
                const double b = hub[c][j - 1].as<double>();
                EXPECT_NEAR(a, b, 1e-12 * std::max(1.0, std::abs(b))) << "propeller " << p << " mode " << j << " component " << c;
            }
            ++compared;
        }
        EXPECT_EQ(compared, 14);
    }
    // rigid fit u_i = t + theta x r_i by least squares over all nodes: residual ~0 for modes 1-6 only
    const Eigen::Index n = static_cast<Eigen::Index>(g["nodes"].size());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * n, 6);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto& x = g["nodes"][static_cast<std::size_t>(i)]["x_m"];
        const Eigen::Vector3d ri(x[0].get<double>(), x[1].get<double>(), x[2].get<double>());
        A.block<3, 3>(3 * i, 0).setIdentity();
        A.block<3, 3>(3 * i, 3) << 0, ri(2), -ri(1), -ri(2), 0, ri(0), ri(1), -ri(0), 0;  // theta x r = -[r]x theta
    }
    const auto qr = A.colPivHouseholderQr();
    for (const auto& m : g["modes"]) {
        Eigen::VectorXd u(3 * n);
        for (Eigen::Index i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) u(3 * i + c) = m["translations_m"][static_cast<std::size_t>(i)][c].get<double>();
        const double rel = (A * qr.solve(u) - u).norm() / u.norm();
        if (m["model_mode"].is_null()) EXPECT_LT(rel, 1e-9) << "rigid mode " << m["mode"];
        else EXPECT_GT(rel, 0.1) << "elastic mode " << m["mode"];
    }
}

TEST(AirframeCli, BadAirframeFileExitsTwoWithFileLineKey) {
    TempDir tmp;
    const fs::path bad = tmp.path() / "bad.yaml";
    writeFile(bad,
              "kind: airframe\nname: bad\nunits: SI\nnodes:\n  - {id: 1, x: [0, 0, 0]}\n  - {id: 2, x: [1, 0, 0]}\n"
              "sections:\n  - {name: s, EA: 1e8, EI_y: 1e5, EI_z: 1e6, GJ: 1e5, mass: 10}\n"
              "beams:\n  - {id: 1, nodes: [1, 3], section: s, orientation: [0, 1, 0], group: wing}\n");
    const auto r = runWhirl({"modes", bad.string()}, tmp.path());
    EXPECT_EQ(r.code, 2) << r;
    EXPECT_NE(r.err.find("bad.yaml:10: key 'beams[0].nodes[1]': unknown node id (got 3)"), std::string::npos) << r;
    const auto o = runWhirl({"modes", kSource + "/models/propeller.yaml", "--out", (tmp.path() / "x").string()}, tmp.path());
    EXPECT_EQ(o.code, 2) << o;
    EXPECT_NE(o.err.find("--out"), std::string::npos) << o;
}
