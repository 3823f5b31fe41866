// The analyses a study run asks of its generated modal model files, handed in by the caller: the whirl program
// gives those of its commands `whirl flutter` (V-g-f, flutter.json), `whirl map` (stability map), `whirl macx`
// (MACX of modes at one speed) and `whirl modes --out` (an airframe's modal model), so the outputs of a run are
// those of the commands.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace whirl::study {

struct AnalysisTools {
    // flutter analysis of a modal model file into outdir (flutter.json, vgf.h5, V-g-f CSVs); returns flutter.json.
    // method "" = the file's, "g" or "pk"; the speeds are the file's flutter section.
    std::function<nlohmann::ordered_json(const std::string& model, const std::string& method, const std::string& outdir)> flutter;
    // stability map at V on the grid into outdir (map.json, map.csv, boundary.csv); returns map.json
    std::function<nlohmann::ordered_json(const std::string& model, double V, const std::string& grid, const std::string& method,
                                         const std::string& outdir)>
        map;
    // MACX of each of `modes` (1-based structural modes) of `model` against the same mode of `reference`, both solved
    // at V; the reference is solved once for every model compared with it
    std::function<std::vector<double>(const std::string& reference, const std::string& model, double V, const std::string& method,
                                      const std::vector<int>& modes)>
        macx;
    // the modal model of a `kind: airframe` file exported into dir; its modal.yaml, or "" for another file
    std::function<std::string(const std::string& file, const std::string& dir)> exportAirframe;
    // Whirl's scripts folder (the plot scripts); asked for only when a plot is made
    std::function<std::string()> scripts_dir;
};

}  // namespace whirl::study
