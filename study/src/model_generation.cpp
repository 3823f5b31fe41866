// The generated modal model of one analysis of a study run (whirl/study/model_generation.hpp).
#include "whirl/study/model_generation.hpp"

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include "whirl/conventions.hpp"
#include "whirl/error.hpp"
#include "whirl/io.hpp"
#include "whirl/propeller/model_file.hpp"
#include "whirl/record.hpp"
#include "whirl/study/input_copies.hpp"
#include "whirl/yaml_text.hpp"

namespace whirl::study {
namespace fs = std::filesystem;

void writeModel(const Study& st, const std::string& path, const std::string& tm_file, double rho, const std::vector<double>& speeds,
                const std::string& dir, const std::string& mask, bool slipstream) {
    YAML::Node n = schema::loadYamlFile(st.structure_file);
    YAML::Node props = n["propellers"];
    if (!props || !props.IsSequence() || props.size() < 1)
        throw InputError(st.structure_file, 0, "propellers", "the structure file of a study needs a propeller attachment");
    auto resolved = [&](const YAML::Node& v) { return schema::resolvePath(st.structure_file, v.as<std::string>()); };
    const std::string study_prop = fs::weakly_canonical(st.propeller_file).string();
    const std::string study_rotation = whirl::toString(propeller::loadPropeller(st.propeller_file).rotation);
    std::vector<std::string> with_tm, own;
    for (std::size_t i = 0; i < props.size(); ++i) {
        YAML::Node a = props[i];
        const std::string name = a["name"] ? a["name"].as<std::string>() : fmt::format("propellers[{}]", i);
        auto input = [&](const std::string& key) {  // a path of the structure file, as seen from the generated file
            a[key] = relativeTo(copyInput(resolved(a[key]), dir), path);
        };
        const bool study_propeller = a["propeller_file"] && fs::weakly_canonical(resolved(a["propeller_file"])).string() == study_prop;
        if (!tm_file.empty() && study_propeller) {
            const bool opposite = a["rotation"] && a["rotation"].as<std::string>() != study_rotation;
            for (const char* k : {"propeller_file", "theodorsen_lag", "lift_lag", "rotor_inertia", "derivatives", "transform", "tm_file", "mirror"})
                a.remove(k);
            a["model"] = "tm";
            a["tm_file"] = relativeTo(tm_file, path);
            if (opposite) a["mirror"] = true;
            a["tm_low_speed"] = "quadratic";  // thesis §3.1.3: below the first TM speed, its TM scaled by (V / V_min)^2
            if (st.steady_loads != "none") a["steady_loads"] = st.steady_loads;  // docs/steady-loads.md
            if (mask != "none") a["mask"] = mask;
            with_tm.push_back(name + (opposite ? " (mirrored)" : "") + (mask != "none" ? ", " + mask : ""));
        } else {
            for (const char* k : {"propeller_file", "tm_file"})
                if (a[k]) input(k);
            if (!tm_file.empty()) own.push_back(name);
        }
        for (const char* k : {"hub_modes_file"})
            if (a[k]) input(k);
    }
    if (!tm_file.empty() && with_tm.empty())
        throw InputError(st.structure_file, 0, "propellers",
                         fmt::format("no attachment names the study's propeller file {} (propeller_file): the TM sets would attach nowhere",
                                     st.propeller_file));
    // the structure's own files (CSV/HDF5 matrices, NASTRAN op4/punch/bdf): referred to where they are (an exported
    // airframe's are inside the run folder)
    if (YAML::Node sn = n["structure"]; sn && sn.IsMap())
        for (const char* k : {"mass_file", "stiffness_file", "damping_file", "op4", "punch", "bdf"})
            if (sn[k]) {
                std::string v = sn[k].as<std::string>(), dataset;
                if (const auto h = v.find(".h5:"); h != std::string::npos) {
                    dataset = v.substr(h + 3);
                    v = v.substr(0, h + 3);
                }
                sn[k] = relativeTo(resolved(YAML::Node(v)), path) + dataset;
            }
    std::string aero_note;
    YAML::Node aero = n["aero"];
    if (slipstream && !(aero && aero.IsMap()))
        throw InputError(st.file, st.slipstreams_line, "slipstream",
                         fmt::format("needs airframe aerodynamics (the key aero of the structure {})", st.structure_file));
    if (aero && aero.IsMap()) {
        for (const char* k : {"grids_file", "grid_modes_file"})
            if (aero[k]) aero[k] = relativeTo(copyInput(resolved(aero[k]), dir), path);
        if (slipstream) {
            if (!st.slipstreams_yaml.empty()) aero["slipstreams"] = YAML::Load(st.slipstreams_yaml);
            if (!aero["slipstreams"])
                throw InputError(st.file, 0, "flutter.slipstreams",
                                 fmt::format("an analysis has slipstream: true, but neither the study nor the structure {} "
                                             "(aero.slipstreams) gives the slipstreams",
                                             st.structure_file));
            aero_note = "; airframe slipstream factors w_kk on";
        } else if (aero["slipstreams"]) {
            aero.remove("slipstreams");
            aero_note = "; the structure file's airframe slipstream factors removed";
        }
        // one Q(k) cache per slipstream state, shared by the analyses (the DLM's default is one per model file)
        if (aero["kind"] && aero["kind"].as<std::string>() == "dlm" && !(aero["cache"] && aero["cache"].as<std::string>() == "none"))
            aero["cache"] = slipstream && aero["slipstreams"] ? "airframe-slipstream.dlm-cache.h5" : "airframe.dlm-cache.h5";
    }
    YAML::Node f = n["flutter"] ? n["flutter"] : YAML::Node(YAML::NodeType::Map);
    f["rho"] = rho;
    f["v_min"] = speeds.front();
    f["v_max"] = speeds.back();
    f["n_speeds"] = static_cast<int>(speeds.size());
    f["method"] = st.method;
    n["flutter"] = f;
    YAML::Emitter e;
    e << n;
    const std::string what = tm_file.empty() ? std::string("the structure file's own")
                                             : fmt::format("{} on {}{}", relativeTo(tm_file, path), fmt::join(with_tm, ", "),
                                                           own.empty() ? "" : fmt::format("; own models: {}", fmt::join(own, ", ")));
    writeFileAtomic(path, fmt::format("# generated by whirl run from {} (study {}); propeller models: {}{}; paths relative to "
                                      "this file\n{}\n",
                                      st.structure_file, st.file, what, aero_note, e.c_str()));
}

}  // namespace whirl::study
