// The study file of the study library (whirl/study/study_file.hpp) under the names the command files use.
#pragma once

#include "whirl/study/study_file.hpp"

namespace whirl::app {
using study::loadStudy;
using study::Study;
using study::StudyCase;
using study::studyConfigs;
using study::studyFileSchema;
using study::StudyMap;
using study::ThesisMode;
}  // namespace whirl::app
