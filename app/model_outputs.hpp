// What the outputs of `whirl hr`, `whirl flutter`, `whirl map` and `whirl macx` share: the conventions block, the
// inputs block of a modal model file, the CSV header, mode names and the progress log of long runs.
#pragma once

#include <chrono>
#include <string>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "whirl/inputs/model_file.hpp"

namespace whirl::app {

// Frame, DOF and load order, load sign and unit system of the propeller matrices (README "Conventions").
nlohmann::ordered_json conventionsJson();

// Progress with ETA on stderr (info level), at most every 10 %.
struct Progress {
    std::string what;
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    int last = -1;
    void operator()(std::size_t done, std::size_t total) {
        const int pct = static_cast<int>(100.0 * done / total);
        if (pct / 10 == last / 10 && done != total) return;
        last = pct;
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (el < 1.0) return;  // short runs stay quiet
        const double eta = done ? el * (total - done) / done : 0.0;
        spdlog::info("{}: {}/{} ({}%), elapsed {:.1f} s, ETA {:.1f} s", what, done, total, pct, el, eta);
    }
};

// The file's name of mode j, "mode j+1" when it names none.
std::string modeName(const flutter::ModalModelFile& m, int j);
// The model, its propellers (with their TM checks), solver, density and conventions of a run on a modal model file.
nlohmann::ordered_json inputsJson(const flutter::ModalModelFile& m, const std::string& method, double rho);
// First line of every CSV written from a modal model file.
std::string csvHeader(const flutter::ModalModelFile& m, const std::string& method, double rho);

}  // namespace whirl::app
