// report.md of a study run: the numbers of the run in the thesis' table forms (flutter speeds, per mode), the
// agreement with the thesis, convergence, a generated discussion (whirl/study/discussion.hpp), identification
// quality, blade-alone stability, stability maps and plots.
#pragma once

#include "whirl/study/run.hpp"

namespace whirl::study {

// report.md of the run folder, from the finished stages of the run (r.quality and r.elapsed_s set)
void writeReport(const RunResult& r);

}  // namespace whirl::study
