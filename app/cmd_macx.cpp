// `whirl macx`: MACX between the modes of two modal models at one airspeed (e.g. HR vs TM propeller), and the modes
// of a model at one airspeed that the study's MACX reports use too.
#include <iostream>

#include <fmt/format.h>

#include "commands.hpp"
#include "model_outputs.hpp"
#include "whirl/error.hpp"
#include "whirl/inputs/model_file.hpp"

namespace whirl::app {
using nlohmann::ordered_json;
using namespace whirl::flutter;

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

namespace {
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
}  // namespace

void registerMacxCommand(CLI::App& app) {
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

}  // namespace whirl::app
