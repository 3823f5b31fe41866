// The thesis' tuned aircraft configurations on Whirl's generic twin (models/aircraft/tuned-wf.yaml "Tuned WF",
// tuned-btf.yaml "Tuned BTF", thesis §5.1.1), exported with their doublet-lattice wing + HTP (aero-dlm.yaml, the
// files' aero_file) and solved by `whirl flutter` with Houbolt-Reed propellers (thesis §5.2: rho 1.255, Mach 0;
// V_D = 142 m/s, 1.4 V_D = 198.8 m/s). The checks assert the kind of instability the tuning aims at, not the
// speeds of the current blade (the propeller's HR derivatives may be re-calibrated):
//  - Tuned WF: whirl flutter inside 1.4 V_D of a symmetric and an antisymmetric engine-on-mount mode, named as
//    the thesis does (§5.3.1: modes 10 and 9, both backward whirl; "symmetric" = both shafts deflected upwards
//    at once, i.e. the hub pitch of the two propellers in phase; "antisymmetric" = in anti-phase);
//  - Tuned BTF: symmetric wing bending-torsion flutter inside 1.4 V_D (thesis Table 5.2, mode 11), no whirl;
//  - both: the g-method (Chen 2000) and p-k (Hassig 1971) give the same flutter points within 1 % (two solvers);
//  - the unmodified generic-twin.yaml: no flutter up to 200 m/s (README.md of models/aircraft);
//  - mode tracking (thesis §5.2, 0-200 m/s in 1 m/s steps): every root of the tracked V-g-f is a root of the
//    flutter equation found afresh at that speed (a run started there from the structural modes), each taken
//    once: none lost, none taken twice through the crossings and veerings of the four whirl modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <set>

#include <nlohmann/json.hpp>

#include "../cli/cli_run.hpp"

using whirl::clitest::kSource;
using whirl::clitest::readFile;
using whirl::clitest::runWhirl;
using whirl::clitest::TempDir;
using whirl::clitest::writeFile;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
constexpr double kVD = 142.0, kVmax = 1.4 * kVD;  // thesis §5.2
const std::string kDir = kSource + "/models/aircraft/";

// `whirl modes MODEL --out DIR` (+ extra arguments); returns the modes' JSON
json exportModel(const std::string& model, const fs::path& dir, const fs::path& cwd, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"modes", model, "--out", dir.string(), "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = runWhirl(args, cwd);
    EXPECT_EQ(r.code, 0) << r;
    return json::parse(r.out);
}

json flutter(const fs::path& model, const fs::path& out, const std::string& method, const std::string& vrange = "") {
    std::vector<std::string> args = {"flutter", model.string(), "--out", out.string(), "--json", "--method", method};
    if (!vrange.empty()) args.insert(args.end(), {"--v-range", vrange});
    const auto r = runWhirl(args, out.parent_path());
    EXPECT_EQ(r.code, 0) << r;
    json j = json::parse(r.out);
    EXPECT_TRUE(j["converged"].get<bool>()) << j["warning_messages"].dump();
    return j;
}

std::complex<double> cplx(const json& a) { return {a[0].get<double>(), a[1].get<double>()}; }

// cosine of the phase between the two hubs' pitch (frame P of each, the same axes on both sides): +1 both shafts
// up at once (symmetric), -1 one up while the other is down (antisymmetric)
double pitchPhase(const json& fp) {
    const auto& w = fp["whirl_per_propeller"];
    EXPECT_EQ(w.size(), 2u);
    const auto a = cplx(w[0]["theta_rad"]), b = cplx(w[1]["theta_rad"]);
    return std::real(a * std::conj(b)) / (std::abs(a) * std::abs(b));
}

bool whirls(const json& fp) {
    for (const auto& w : fp["whirl_per_propeller"])
        if (w["direction"] == "forward" || w["direction"] == "backward") return true;
    return false;
}

// onset points inside 1.4 V_D
std::vector<json> onsets(const json& fl) {
    std::vector<json> v;
    for (const auto& fp : fl["flutter_points"])
        if (fp["onset"].get<bool>() && !fp["divergence"].get<bool>() && fp["v_m_s"].get<double>() < kVmax) v.push_back(fp);
    return v;
}

// the structural mode (whirl modes --json) a branch starts from: the exported names are "modeN"
const json& structuralMode(const json& modes, const json& fp) {
    const int n = std::stoi(fp["name"].get<std::string>().substr(4));
    return modes["modes"][static_cast<std::size_t>(n - 1)];
}

// the same flutter points by both methods: V and f within 1 %
void expectMethodsAgree(const json& g, const json& pk) {
    const auto a = onsets(g), b = onsets(pk);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i]["mode"], b[i]["mode"]);
        const double vg = a[i]["v_m_s"].get<double>(), vp = b[i]["v_m_s"].get<double>();
        const double fg = a[i]["f_hz"].get<double>(), fpk = b[i]["f_hz"].get<double>();
        std::printf("  %s: g-method %.2f m/s %.3f Hz, p-k %.2f m/s %.3f Hz\n", a[i]["name"].get<std::string>().c_str(), vg, fg, vp, fpk);
        EXPECT_LT(std::abs(vg - vp), 0.01 * vg);
        EXPECT_LT(std::abs(fg - fpk), 0.01 * fg);
    }
}
}  // namespace

// Tuned WF: HR whirl flutter of an antisymmetric and a symmetric engine-on-mount (pylon pitch/yaw) mode inside
// 1.4 V_D, both backward whirl on both propellers (thesis §5.3.1, Table 5.1: modes 9 and 10, 124.81 / 158.77 m/s).
TEST(TunedAircraft, TunedWfHasSymmetricAndAntisymmetricWhirlFlutterInside1p4VdByBothMethods) {
    TempDir tmp;
    const json modes = exportModel(kDir + "tuned-wf.yaml", tmp.path() / "wf", tmp.path());
    const fs::path model = tmp.path() / "wf" / "modal-nastran.yaml";
    ASSERT_NE(readFile(model).find("kind: dlm"), std::string::npos);  // the aero_file arrived in the export
    const json g = flutter(model, tmp.path() / "fl-g", "g"), pk = flutter(model, tmp.path() / "fl-pk", "pk");
    EXPECT_EQ(g["airframe_aero"], "dlm");
    int sym = 0, anti = 0;
    std::set<std::string> start_symmetry;
    for (const auto& fp : onsets(g)) {
        ASSERT_TRUE(whirls(fp)) << fp.dump();  // the only instabilities below 1.4 V_D are whirl flutter
        for (const auto& w : fp["whirl_per_propeller"]) EXPECT_EQ(w["direction"], "backward") << fp.dump();
        const json& sm = structuralMode(modes, fp);
        EXPECT_NE(sm["kind"].get<std::string>().find("engine on mount"), std::string::npos) << sm["kind"];
        const double c = pitchPhase(fp);
        std::printf("  whirl flutter %s (%s): %.2f m/s, %.3f Hz, hub pitch phase cos %.3f\n", fp["name"].get<std::string>().c_str(),
                    sm["kind"].get<std::string>().c_str(), fp["v_m_s"].get<double>(), fp["f_hz"].get<double>(), c);
        if (c > 0.5) ++sym;
        if (c < -0.5) ++anti;
        start_symmetry.insert(sm["symmetry"].get<std::string>());
    }
    EXPECT_EQ(sym, 1);
    EXPECT_EQ(anti, 1);
    // both propellers turn the same way, so the gyroscopic coupling mixes the mirror-symmetric and antisymmetric
    // mount modes (equal yaw comes with equal pitch): each whirl branch starts from one of each kind
    EXPECT_EQ(start_symmetry, (std::set<std::string>{"symmetric", "antisymmetric"}));
    expectMethodsAgree(g, pk);
}

// Tuned BTF: symmetric wing bending-torsion flutter inside 1.4 V_D with HR propellers and the DLM wing (thesis
// Table 5.2: 159.84 m/s, mode 11); the whirl modes stay stable.
TEST(TunedAircraft, TunedBtfHasSymmetricBendingTorsionFlutterInside1p4VdByBothMethods) {
    TempDir tmp;
    const json modes = exportModel(kDir + "tuned-btf.yaml", tmp.path() / "btf", tmp.path());
    const fs::path model = tmp.path() / "btf" / "modal-nastran.yaml";
    const json g = flutter(model, tmp.path() / "fl-g", "g"), pk = flutter(model, tmp.path() / "fl-pk", "pk");
    const auto pts = onsets(g);
    ASSERT_EQ(pts.size(), 1u) << g["flutter_points"].dump();
    const json& fp = pts[0];
    EXPECT_FALSE(whirls(fp)) << fp.dump();
    const json& sm = structuralMode(modes, fp);
    const std::string kind = sm["kind"].get<std::string>();
    std::printf("  flutter %s (%s): %.2f m/s, %.3f Hz, hub pitch phase cos %.3f\n", fp["name"].get<std::string>().c_str(),
                kind.c_str(), fp["v_m_s"].get<double>(), fp["f_hz"].get<double>(), pitchPhase(fp));
    EXPECT_EQ(sm["symmetry"], "symmetric");
    EXPECT_NE(kind.find("wing"), std::string::npos) << kind;
    EXPECT_GT(pitchPhase(fp), 0.9);  // the engines pitch with the wing's torsion, in phase
    // a bending-torsion mode: the flutter frequency lies between the symmetric out-of-plane bending and torsion
    double f_bend = 0, f_tors = 0;
    for (const auto& m : modes["modes"]) {
        const std::string k = m["kind"].get<std::string>();
        if (f_bend == 0 && k == "wing symmetric out-of-plane bending") f_bend = m["freq_hz"].get<double>();
        if (f_tors == 0 && k.find("symmetric torsion") != std::string::npos && k.find("antisymmetric") == std::string::npos)
            f_tors = m["freq_hz"].get<double>();
    }
    ASSERT_GT(f_bend, 0.0);
    ASSERT_GT(f_tors, f_bend);
    EXPECT_GT(fp["f_hz"].get<double>(), f_bend);
    EXPECT_LT(fp["f_hz"].get<double>(), f_tors);
    for (const auto& p : g["flutter_points"]) EXPECT_FALSE(whirls(p) && p["onset"].get<bool>()) << p.dump();
    expectMethodsAgree(g, pk);
}

// The unmodified aircraft: HR alone (inline modal.yaml, 0-200 m/s) and HR with the DLM wing + HTP give no flutter.
TEST(TunedAircraft, UnmodifiedAircraftHasNoFlutterUpTo200) {
    TempDir tmp;
    std::string t = readFile(kDir + "generic-twin.yaml");
    const std::string rel = "propeller_file: ../propeller.yaml";
    for (auto p = t.find(rel); p != std::string::npos; p = t.find(rel)) t.replace(p, rel.size(), "propeller_file: " + kSource + "/models/propeller.yaml");
    t += "aero_file: " + kDir + "aero-dlm.yaml\n";
    writeFile(tmp.path() / "twin.yaml", t);
    exportModel((tmp.path() / "twin.yaml").string(), tmp.path() / "tw", tmp.path(), {"--modes", "30"});
    const json hr = flutter(tmp.path() / "tw" / "modal.yaml", tmp.path() / "fl-hr", "g");
    EXPECT_EQ(hr["speeds_m_s"].back().get<double>(), 200.0);
    EXPECT_TRUE(hr["flutter_points"].empty()) << hr["flutter_points"].dump();
    const json dlm = flutter(tmp.path() / "tw" / "modal-nastran.yaml", tmp.path() / "fl-dlm", "g");
    EXPECT_EQ(dlm["speeds_m_s"].back().get<double>(), 200.0);
    EXPECT_TRUE(dlm["flutter_points"].empty()) << dlm["flutter_points"].dump();
}

// Mode tracking on Tuned WF over 1-200 m/s in 1 m/s steps (the DLM needs V > 0): at a set of speeds, the tracked
// branches' roots (sigma + i omega) and the roots found afresh from the structural modes at that speed are the same
// set, one to one; and no two branches hold the same root at any speed.
TEST(TunedAircraft, TunedWfModeTrackingTakesEveryRootOnce) {
    TempDir tmp;
    exportModel(kDir + "tuned-wf.yaml", tmp.path() / "wf", tmp.path());
    const fs::path model = tmp.path() / "wf" / "modal-nastran.yaml";
    const json tr = flutter(model, tmp.path() / "track", "g", "1:200:200");
    const auto& br = tr["modes"];
    const std::size_t n = br.size(), ns = tr["speeds_m_s"].size();
    ASSERT_EQ(n, 24u);  // modes 7-30
    ASSERT_EQ(ns, 200u);
    auto root = [](const json& b, std::size_t i) {
        return std::complex<double>(b["sigma_1_s"][i].get<double>(), 2.0 * M_PI * b["f_hz"][i].get<double>());
    };
    // no root taken twice: distinct roots at every speed (separation relative to the root's size)
    double min_sep = 1e300;
    for (std::size_t i = 0; i < ns; ++i)
        for (std::size_t a = 0; a < n; ++a) {
            ASSERT_EQ(br[a]["v_m_s"].size(), ns);
            for (std::size_t b = a + 1; b < n; ++b)
                min_sep = std::min(min_sep, std::abs(root(br[a], i) - root(br[b], i)) / std::abs(root(br[a], i)));
        }
    std::printf("  smallest relative distance of two tracked roots at one speed: %.3e\n", min_sep);
    EXPECT_GT(min_sep, 1e-6);  // a root taken twice: the same root to the solvers tolerance (the 1e-6 of the match below)
    // none lost: the tracked set equals the fresh set at speeds across the whirl modes' veerings and flutter points
    for (const int v : {30, 80, 125, 150, 190}) {
        const json fr = flutter(model, tmp.path() / ("fresh-" + std::to_string(v)), "g", std::to_string(v) + ":" + std::to_string(v + 1) + ":2");
        const std::size_t it = static_cast<std::size_t>(v - 1);
        ASSERT_EQ(tr["speeds_m_s"][it].get<double>(), v);
        std::vector<std::complex<double>> a, b;
        for (std::size_t k = 0; k < n; ++k) {
            a.push_back(root(br[k], it));
            b.push_back(root(fr["modes"][k], 0));
        }
        // match greedily by distance: every fresh root has its own tracked root within 1e-6 relative
        std::vector<bool> used(n, false);
        for (const auto& z : b) {
            std::size_t best = n;
            double d = 1e300;
            for (std::size_t k = 0; k < n; ++k)
                if (!used[k] && std::abs(a[k] - z) < d) {
                    d = std::abs(a[k] - z);
                    best = k;
                }
            ASSERT_LT(best, n);
            used[best] = true;
            EXPECT_LT(d, 1e-6 * std::abs(z)) << "at " << v << " m/s: fresh root " << z << " has no tracked root (nearest " << a[best] << ")";
        }
    }
}

// A bad aero_file is an input error (exit 2) naming the file, the key and the rule.
TEST(TunedAircraft, BadAeroFileExitsTwoNamingFileAndKey) {
    TempDir tmp;
    std::string t = readFile(kDir + "tuned-wf.yaml");
    const std::string rel = "propeller_file: ../propeller.yaml";
    for (auto p = t.find(rel); p != std::string::npos; p = t.find(rel)) t.replace(p, rel.size(), "propeller_file: " + kSource + "/models/propeller.yaml");
    const std::string key = "aero_file: aero-dlm.yaml";
    const auto at = t.find(key);
    ASSERT_NE(at, std::string::npos);
    const fs::path af = tmp.path() / "wf.yaml";
    writeFile(af, t);  // aero-dlm.yaml is not beside this copy
    auto r = runWhirl({"modes", af.string(), "--out", (tmp.path() / "x").string()}, tmp.path());
    EXPECT_EQ(r.code, 2) << r;
    EXPECT_NE(r.err.find(af.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("key 'aero_file'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
    // a fragment with a key the export writes itself
    writeFile(tmp.path() / "aero-dlm.yaml", readFile(kDir + "aero-dlm.yaml") + "propellers: []\n");
    r = runWhirl({"modes", af.string(), "--out", (tmp.path() / "y").string()}, tmp.path());
    EXPECT_EQ(r.code, 2) << r;
    EXPECT_NE(r.err.find((tmp.path() / "aero-dlm.yaml").string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("key 'propellers'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("holds only `aero:` and `flutter:`"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(tmp.path() / "y" / "modal-nastran.yaml"));
}

namespace {
// a copy of models/aircraft/FILE in `dir` with the propeller file absolute and `aero_file` naming `aero` (absolute)
fs::path airframeWithAero(const std::string& file, const fs::path& dir, const std::string& aero) {
    std::string t = readFile(kDir + file);
    const std::string rel = "propeller_file: ../propeller.yaml";
    for (auto p = t.find(rel); p != std::string::npos; p = t.find(rel)) t.replace(p, rel.size(), "propeller_file: " + kSource + "/models/propeller.yaml");
    const std::string key = "\naero_file: aero-dlm.yaml";  // the key, not the header's mention
    const auto at = t.find(key);
    EXPECT_NE(at, std::string::npos);
    t.replace(at, key.size(), "\naero_file: " + aero);
    const fs::path af = dir / file;
    writeFile(af, t);
    return af;
}
}  // namespace

// Tuned BTF with Theodorsen strips (aero-strips.yaml: the DLM's wing and HTP planform on the same node lines) against
// the doublet lattice (aero-dlm.yaml): the same symmetric bending-torsion branch flutters inside 1.4 V_D, no whirl,
// at nearly the same frequency; strip theory has no tip loss (full two-dimensional lift up to the tips, where the
// torsion and bending of the branch are largest), so it flutters at a lower speed than the DLM, within 15 %.
TEST(TunedAircraft, TunedBtfFluttersInBendingTorsionWithStripsAsWithTheDlm) {
    TempDir tmp;
    json fp[2];
    const char* aero[2] = {"aero-strips.yaml", "aero-dlm.yaml"};
    for (int i = 0; i < 2; ++i) {
        const fs::path dir = tmp.path() / aero[i];
        fs::create_directories(dir);
        const fs::path af = airframeWithAero("tuned-btf.yaml", dir, kDir + aero[i]);
        const json modes = exportModel(af.string(), dir / "export", dir);
        const json g = flutter(dir / "export" / "modal-nastran.yaml", dir / "fl", "g");
        EXPECT_EQ(g["airframe_aero"], i == 0 ? "theodorsen_strips" : "dlm");
        const auto on = onsets(g);
        ASSERT_EQ(on.size(), 1u) << g["flutter_points"].dump();
        fp[i] = on[0];
        EXPECT_FALSE(whirls(fp[i])) << fp[i].dump();
        const json& sm = structuralMode(modes, fp[i]);
        EXPECT_EQ(sm["symmetry"], "symmetric") << sm.dump();
        std::printf("  %s: %s (%s) %.2f m/s, %.3f Hz\n", aero[i], fp[i]["name"].get<std::string>().c_str(),
                    sm["kind"].get<std::string>().c_str(), fp[i]["v_m_s"].get<double>(), fp[i]["f_hz"].get<double>());
    }
    EXPECT_EQ(fp[0]["name"], fp[1]["name"]);  // the same structural branch
    const double vs = fp[0]["v_m_s"].get<double>(), vd = fp[1]["v_m_s"].get<double>();
    EXPECT_LT(vs, vd);
    EXPECT_GT(vs, 0.85 * vd);
    EXPECT_NEAR(fp[0]["f_hz"].get<double>(), fp[1]["f_hz"].get<double>(), 0.02 * fp[1]["f_hz"].get<double>());
}

// A bad line of strips is an input error (exit 2) naming the aero_file, the key and the rule; nothing is exported.
TEST(TunedAircraft, BadStripLineExitsTwoNamingTheKey) {
    TempDir tmp;
    const std::string good = readFile(kDir + "aero-strips.yaml");
    struct Case {
        std::string from, to, key, rule;
    };
    const std::vector<Case> cases = {
        {"nodes: [90, 89,", "nodes: [99990, 89,", "aero.strip_lines[0].nodes[0]", "not a node of the airframe"},
        {"nodes: [127, 126, 125, 124, 123, 122, 121, 120, 119, 118, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117]",
         "nodes: [127]", "aero.strip_lines[1].nodes", "at least 2 nodes"},
        {"chord: 1900", "chord: 0", "aero.strip_lines[0].chord", "> 0"},
        {"n_strips: 34,", "n_strips: 34, edges: [0, 17000],", "aero.strip_lines[0].n_strips", "not both"},
        {"  kind: theodorsen_strips\n", "  kind: theodorsen_strips\n  tip_loss: true\n", "aero.tip_loss", "unknown key"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const Case& c = cases[i];
        std::string t = good;
        const auto at = t.find(c.from);
        ASSERT_NE(at, std::string::npos) << c.from;
        t.replace(at, c.from.size(), c.to);
        const fs::path dir = tmp.path() / std::to_string(i);
        fs::create_directories(dir);
        const fs::path aero = dir / "aero-strips.yaml";
        writeFile(aero, t);
        const fs::path af = airframeWithAero("tuned-btf.yaml", dir, aero.string());
        const auto r = runWhirl({"modes", af.string(), "--out", (dir / "x").string()}, dir);
        EXPECT_EQ(r.code, 2) << r;
        EXPECT_NE(r.err.find(aero.string()), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("key '" + c.key + "'"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.rule), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "x" / "modal-nastran.yaml"));
    }
}

// The chapter-5 BTF study (study-tuned-btf.yaml, quick variant) switched to strips by the airframe's one key
// `aero_file`, with the slipstream factor on the HR analysis (hr_slipstream): the study exports the strips, its HR
// model carries the slipstreams, and they act (w_kk = 1.056 on the wing strips behind the propellers: V_F moves,
// by less than 2 %, against `whirl flutter` on the study's own export without them).
TEST(TunedAircraft, TunedBtfStudySwitchesToStripsByTheAeroFileAndTakesTheSlipstream) {
    TempDir tmp;
    airframeWithAero("tuned-btf.yaml", tmp.path(), kDir + "aero-strips.yaml");
    std::string st = readFile(kDir + "study-tuned-btf.yaml");
    const std::string prop = "propeller_file: ../propeller.yaml", th = "  thesis_hr_modes:";
    ASSERT_NE(st.find(prop), std::string::npos);
    st.replace(st.find(prop), prop.size(), "propeller_file: " + kSource + "/models/propeller.yaml");
    ASSERT_NE(st.find(th), std::string::npos);
    st.replace(st.find(th), th.size(), "  hr_slipstream: true\n" + th);
    writeFile(tmp.path() / "study.yaml", st);
    const auto r = runWhirl({"run", (tmp.path() / "study.yaml").string(), "--quick", "--out", (tmp.path() / "run").string()}, tmp.path());
    ASSERT_EQ(r.code, 0) << r;
    const fs::path run = tmp.path() / "run";
    EXPECT_NE(readFile(run / "models" / "hr.yaml").find("slipstreams:"), std::string::npos);
    const json hr = json::parse(readFile(run / "flutter" / "hr" / "flutter.json"));
    EXPECT_EQ(hr["airframe_aero"], "theodorsen_strips");
    const auto on = onsets(hr);
    ASSERT_EQ(on.size(), 1u) << hr["flutter_points"].dump();
    const json plain = flutter(run / "structure" / "modal-nastran.yaml", tmp.path() / "plain", "g");
    const auto on0 = onsets(plain);
    ASSERT_EQ(on0.size(), 1u);
    EXPECT_EQ(on[0]["name"], on0[0]["name"]);
    const double v = on[0]["v_m_s"].get<double>(), v0 = on0[0]["v_m_s"].get<double>();
    std::printf("  strips, HR: %.2f m/s with the slipstream factor, %.2f m/s without\n", v, v0);
    EXPECT_GT(std::abs(v - v0), 0.01);
    EXPECT_LT(std::abs(v - v0), 0.02 * v0);
}
