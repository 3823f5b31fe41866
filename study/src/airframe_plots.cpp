// V-g-f plots with close-ups and mode sketches of an aircraft study (whirl/study/airframe_plots.hpp).
#include "whirl/study/airframe_plots.hpp"

#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "whirl/yaml_text.hpp"

namespace whirl::study {
using nlohmann::ordered_json;

std::string airframeFlutterPlots(const std::vector<Analysis>& an, const std::string& dir, const std::string& geometry,
                                 const PlotSetup& plots) {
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
        const std::string why = plot(plots, "plot_vgf.py", {d + "/flutter.json", "--out", dir + "/" + vgf, "--closeups", "--title",
                                                     fmt::format("{} (models/{}.yaml): V-g-f of the airframe's elastic modes {}-{} "
                                                                 "(flutter modes 1-{}), {}, frame P, SI",
                                                                 a.label, a.name, n_rigid + 1, n_all, n_all - n_rigid,
                                                                 a.json.value("method", std::string()))});
        if (!why.empty()) spdlog::warn("plot of {}: {}", a.name, why);
        const auto& fps = a.json["flutter_points"];
        if (fps.empty()) continue;
        r << "### " << a.label << "\n\n" << (why.empty() ? fmt::format("![V-g-f {}]({})\n\n", a.label, vgf) : "V-g-f: " + why + "\n\n");
        for (std::size_t k = 0; k < fps.size(); ++k) {
            const auto& fp = fps[k];
            if (!fp["onset"].get<bool>() || fp["divergence"].get<bool>()) continue;
            const std::string png = fmt::format("plots/shape_{}_{}.png", a.name, k + 1);
            const std::string w = plot(plots, "plot_modeshape.py", {d + "/flutter.json", "--geometry", geometry, "--point",
                                                             std::to_string(k + 1), "--out", dir + "/" + png});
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

}  // namespace whirl::study
