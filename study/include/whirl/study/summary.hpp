// The tables of a study run: flutter_speeds.csv (one row per analysis), the identification quality of its TM sets and
// summary.json (flutter speeds, analyses with their per-mode onsets, maps, TM quality).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "whirl/identify/sweep.hpp"
#include "whirl/study/run.hpp"
#include "whirl/tm/set.hpp"

namespace whirl::study {

// flutter_speeds.csv of the run folder
void writeFlutterSpeedsCsv(const RunResult& r);
// per TM set: its method (pulse, linear), the largest quality measures and the speeds where the blade alone is unstable
nlohmann::ordered_json tmQuality(const std::vector<tm::TransferMatrixSet>& tms, const std::vector<identify::SweepCaseResult>& sweep);
// summary.json of the run folder (r.quality and r.elapsed_s set); returns it
nlohmann::ordered_json writeSummary(const RunResult& r);

}  // namespace whirl::study
