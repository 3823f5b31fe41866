// MPI for sweeps (whirl/study/mpi.hpp, the study library) under the names the command files use.
#pragma once

#include "whirl/study/mpi.hpp"

namespace whirl::app {
namespace mpi = study::mpi;
using study::QuietExit;
}  // namespace whirl::app
