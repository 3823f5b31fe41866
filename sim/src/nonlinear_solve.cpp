// SUNDIALS KINSOL wrapper (SUNDIALS 6: every object needs a SUNContext).
#include <cmath>
#include <exception>
#include <limits>

#include <fmt/format.h>
#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "whirl/error.hpp"
#include "whirl/sim/nonlinear_solve.hpp"

namespace whirl::sim {

namespace {
struct UserData {
    const std::function<void(const std::vector<double>&, std::vector<double>&)>* f;
    std::vector<double> x, r;
    std::exception_ptr error;  // what the residual function threw (passed on after KINSOL returns)
};
int residual(N_Vector u, N_Vector fval, void* data) {
    auto* d = static_cast<UserData*>(data);
    const int n = static_cast<int>(d->x.size());
    for (int i = 0; i < n; ++i) d->x[i] = NV_Ith_S(u, i);
    try {
        (*d->f)(d->x, d->r);
    } catch (...) {
        d->error = std::current_exception();
        return -1;  // unrecoverable: KINSOL stops
    }
    for (int i = 0; i < n; ++i) {
        if (!std::isfinite(d->r[i])) return 1;  // recoverable: KINSOL's line search backs off
        NV_Ith_S(fval, i) = d->r[i];
    }
    return 0;
}
}  // namespace

NonlinearResult solveNonlinear(const std::function<void(const std::vector<double>&, std::vector<double>&)>& f,
                               std::vector<double> x0, double ftol, const std::string& what) {
    NonlinearResult out;
    const int n = static_cast<int>(x0.size());
    if (n == 0) {
        out.x = x0;
        return out;
    }
    SUNContext ctx = nullptr;
    if (SUNContext_Create(nullptr, &ctx) != 0) throw Error("KINSOL: cannot create SUNContext");
    N_Vector u = N_VNew_Serial(n, ctx), scale = N_VNew_Serial(n, ctx);
    for (int i = 0; i < n; ++i) NV_Ith_S(u, i) = x0[i];
    N_VConst(1.0, scale);
    SUNMatrix J = SUNDenseMatrix(n, n, ctx);
    SUNLinearSolver LS = SUNLinSol_Dense(u, J, ctx);
    void* mem = KINCreate(ctx);
    UserData data{&f, std::vector<double>(n), std::vector<double>(n), nullptr};
    KINInit(mem, residual, u);
    KINSetUserData(mem, &data);
    KINSetLinearSolver(mem, LS, J);
    KINSetFuncNormTol(mem, ftol);
    KINSetScaledStepTol(mem, 1e-14);
    KINSetNumMaxIters(mem, 200);
    KINSetMaxSetupCalls(mem, 1);  // fresh Jacobian every iteration: small systems, robust
    KINSetPrintLevel(mem, 0);
    const int flag = KINSol(mem, u, KIN_LINESEARCH, scale, scale);
    long nit = 0;
    KINGetNumNonlinSolvIters(mem, &nit);
    out.iterations = static_cast<int>(nit);
    out.flag = flag;
    out.x.resize(n);
    for (int i = 0; i < n; ++i) out.x[i] = NV_Ith_S(u, i);
    KINFree(&mem);
    SUNLinSolFree(LS);
    SUNMatDestroy(J);
    N_VDestroy(u);
    N_VDestroy(scale);
    SUNContext_Free(&ctx);
    if (data.error) rethrowWithContext(data.error, fmt::format("{}: the residual function failed", what));
    // the residual at the returned point, whatever the flag (KIN_STEP_LT_STPTOL = 2 means the step stalled, not
    // that F is small)
    std::vector<double> r(n);
    f(out.x, r);
    double rmax = 0.0;
    bool finite = true;
    for (double v : r) {
        finite = finite && std::isfinite(v);
        rmax = std::max(rmax, std::abs(v));
    }
    out.residual = finite ? rmax : std::numeric_limits<double>::infinity();
    if (flag < 0 || !finite || rmax > ftol)
        throw Error(fmt::format("{}: Newton iteration (KINSOL) did not converge (flag {}{}, {} iterations, residual {:.3g} "
                                "> tolerance {:.3g})",
                                what, flag, flag == KIN_STEP_LT_STPTOL ? ": step below tolerance" : "", nit, out.residual, ftol));
    return out;
}

}  // namespace whirl::sim
