// Newton solve of a system of nonlinear equations (SUNDIALS KINSOL): the steady states of the blades.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace whirl::sim {

// Newton solve of F(x) = 0 with SUNDIALS KINSOL (dense, line search). Converged means max_i |F_i(x)| <= ftol,
// checked on the returned x whatever KINSOL's flag (KIN_STEP_LT_STPTOL alone is not convergence: the step
// stalled). Throws whirl::Error naming `what`, the flag and the residual otherwise.
struct NonlinearResult {
    std::vector<double> x;
    int iterations = 0;
    double residual = 0;      // max_i |F_i(x)| at the returned x
    int flag = 0;             // KINSOL's return flag (0 success, 1 initial guess ok, 2 step below tolerance)
};
NonlinearResult solveNonlinear(const std::function<void(const std::vector<double>&, std::vector<double>&)>& f,
                               std::vector<double> x0, double ftol, const std::string& what);

}  // namespace whirl::sim
