// The CVODE run (cvode_run.hpp): SUNDIALS CVODE's BDF method on the free states of a prescribed-hub System, with the
// block-diagonal Newton matrix of the independent blades. SimTK translation unit: no Eigen here.
#include "cvode_run.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "whirl/error.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

namespace {
// A direct linear solver for CVODE's Newton matrix I - gamma J with J block diagonal (FreeStates): each diagonal
// block of the dense matrix factorized by LU with partial pivoting, the entries outside the blocks ignored (zero).
struct BlockLu {
    int blocks = 0, m = 0, n = 0;
    std::vector<double> lu;  // block b: m x m, column-major, at b m^2
    std::vector<int> piv;

    static BlockLu* of(SUNLinearSolver S) { return static_cast<BlockLu*>(S->content); }
    static SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
    static SUNLinearSolver_ID id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
    static int setup(SUNLinearSolver S, SUNMatrix A) {
        BlockLu& L = *of(S);
        const int m = L.m;
        const sunrealtype* a = SUNDenseMatrix_Data(A);  // column-major, n x n
        for (int b = 0; b < L.blocks; ++b) {
            double* c = &L.lu[static_cast<std::size_t>(b) * m * m];
            int* p = &L.piv[static_cast<std::size_t>(b) * m];
            const int o = b * m;
            for (int j = 0; j < m; ++j)
                for (int i = 0; i < m; ++i) c[j * m + i] = a[static_cast<std::size_t>(o + j) * L.n + o + i];
            for (int k = 0; k < m; ++k) {
                int r = k;
                for (int i = k + 1; i < m; ++i)
                    if (std::abs(c[k * m + i]) > std::abs(c[k * m + r])) r = i;
                p[k] = r;
                if (c[k * m + r] == 0.0) return SUNLS_LUFACT_FAIL;
                if (r != k)
                    for (int j = 0; j < m; ++j) std::swap(c[j * m + k], c[j * m + r]);
                const double inv = 1.0 / c[k * m + k];
                for (int i = k + 1; i < m; ++i) c[k * m + i] *= inv;
                for (int j = k + 1; j < m; ++j) {
                    const double f = c[j * m + k];
                    if (f != 0.0)
                        for (int i = k + 1; i < m; ++i) c[j * m + i] -= c[k * m + i] * f;
                }
            }
        }
        return SUNLS_SUCCESS;
    }
    static int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector rhs, sunrealtype) {
        BlockLu& L = *of(S);
        const int m = L.m;
        N_VScale(1.0, rhs, x);
        sunrealtype* v = N_VGetArrayPointer(x);
        for (int b = 0; b < L.blocks; ++b) {
            const double* c = &L.lu[static_cast<std::size_t>(b) * m * m];
            const int* p = &L.piv[static_cast<std::size_t>(b) * m];
            double* y = v + b * m;
            for (int k = 0; k < m; ++k) std::swap(y[k], y[p[k]]);  // the row swaps (whole rows, L included)
            for (int k = 0; k < m; ++k)                              // L (unit diagonal)
                for (int i = k + 1; i < m; ++i) y[i] -= c[k * m + i] * y[k];
            for (int k = m - 1; k >= 0; --k) {  // U
                y[k] /= c[k * m + k];
                for (int i = 0; i < k; ++i) y[i] -= c[k * m + i] * y[k];
            }
        }
        return SUNLS_SUCCESS;
    }
    static int free(SUNLinearSolver S) {
        delete of(S);
        S->content = nullptr;
        SUNLinSolFreeEmpty(S);
        return 0;
    }
};
}  // namespace

CvodeRun::~CvodeRun() {
    if (ls) SUNLinSolFree(ls);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (mem) CVodeFree(&mem);
    if (ctx) SUNContext_Free(&ctx);
}

void CvodeRun::load(double t, N_Vector v) const {
    s->setTime(t);
    Vector& Y = s->updY();
    const sunrealtype* d = N_VGetArrayPointer(v);
    for (std::size_t k = 0; k < free.y.size(); ++k) Y[free.y[k]] = free.ref[k] + free.unit[k] * d[k];
    system->prescribe(*s);
    system->realize(*s, Stage::Acceleration);
}

int CvodeRun::rhs(sunrealtype t, N_Vector v, N_Vector vdot, void* user) {
    auto* r = static_cast<CvodeRun*>(user);
    try {
        r->load(t, v);
        const Vector& yd = r->s->getYDot();
        sunrealtype* o = N_VGetArrayPointer(vdot);
        for (std::size_t k = 0; k < r->free.y.size(); ++k) o[k] = yd[r->free.y[k]] / r->free.unit[k];
        return 0;
    } catch (const std::exception& e) {
        r->error = e.what();
        return -1;
    }
}

int CvodeRun::jac(sunrealtype t, N_Vector v, N_Vector fv, SUNMatrix J, void* user, N_Vector tmp1, N_Vector tmp2,
                  N_Vector tmp3) {
    auto* r = static_cast<CvodeRun*>(user);
    const int n = static_cast<int>(r->free.y.size()), m = r->free.block, nb = r->free.blocks;
    if (CVodeGetErrWeights(r->mem, tmp1) < 0) return -1;
    sunrealtype h = 0;
    CVodeGetCurrentStep(r->mem, &h);
    const sunrealtype uround = std::numeric_limits<sunrealtype>::epsilon(), srur = std::sqrt(uround);
    const sunrealtype fnorm = N_VWrmsNorm(fv, tmp1);
    const sunrealtype min_inc = fnorm != 0 ? 1000 * std::abs(h) * uround * n * fnorm : 1.0;
    const sunrealtype* w = N_VGetArrayPointer(tmp1);
    const sunrealtype* y0 = N_VGetArrayPointer(v);
    const sunrealtype* f0 = N_VGetArrayPointer(fv);
    N_VScale(1.0, v, tmp2);
    sunrealtype* yp = N_VGetArrayPointer(tmp2);
    const sunrealtype* fp = N_VGetArrayPointer(tmp3);
    SUNMatZero(J);
    sunrealtype* a = SUNDenseMatrix_Data(J);  // column-major
    std::vector<sunrealtype> inc(nb);
    for (int k = 0; k < m; ++k) {
        for (int b = 0; b < nb; ++b) {
            const int j = b * m + k;
            inc[b] = std::max({srur * std::abs(y0[j]), min_inc / w[j], srur * r->free.typ[j]});
            yp[j] = y0[j] + inc[b];
            inc[b] = yp[j] - y0[j];
        }
        const int flag = rhs(t, tmp2, tmp3, user);
        ++r->jac_rhs;
        if (flag != 0) return flag;
        for (int b = 0; b < nb; ++b) {
            const int j = b * m + k;
            for (int i = b * m; i < (b + 1) * m; ++i) a[static_cast<std::size_t>(j) * n + i] = (fp[i] - f0[i]) / inc[b];
            yp[j] = y0[j];
        }
    }
    return 0;
}

void CvodeRun::check(int flag, const char* what) const {
    if (flag < 0)
        throw Error(fmt::format("CVODE (BDF) {} failed (flag {}){}", what, flag, error.empty() ? "" : ": " + error));
}

void CvodeRun::init(double t0, double accuracy) {
    const int n = static_cast<int>(free.y.size());
    if (SUNContext_Create(nullptr, &ctx) != 0) throw Error("CVODE: cannot create SUNContext");
    y = N_VNew_Serial(n, ctx);
    sunrealtype* d = N_VGetArrayPointer(y);
    for (int k = 0; k < n; ++k) d[k] = (s->getY()[free.y[k]] - free.ref[k]) / free.unit[k];
    mem = CVodeCreate(CV_BDF, ctx);
    if (!mem) throw Error("CVODE: cannot create the integrator");
    check(CVodeInit(mem, rhs, t0, y), "initialisation");
    check(CVodeSetUserData(mem, this), "user data");
    check(CVodeSStolerances(mem, accuracy, accuracy), "tolerances");
    A = SUNDenseMatrix(n, n, ctx);
    const bool blocked = free.blocks > 1;
    if (blocked) {
        ls = SUNLinSolNewEmpty(ctx);
        if (!ls) throw Error("CVODE: cannot create the linear solver");
        auto* L = new BlockLu;
        L->blocks = free.blocks;
        L->m = free.block;
        L->n = n;
        L->lu.resize(static_cast<std::size_t>(free.blocks) * free.block * free.block);
        L->piv.resize(static_cast<std::size_t>(free.blocks) * free.block);
        ls->content = L;
        ls->ops->gettype = BlockLu::type;
        ls->ops->getid = BlockLu::id;
        ls->ops->setup = BlockLu::setup;
        ls->ops->solve = BlockLu::solve;
        ls->ops->free = BlockLu::free;
    } else {
        ls = SUNLinSol_Dense(y, A, ctx);
    }
    check(CVodeSetLinearSolver(mem, ls, A), "linear solver");
    if (blocked) check(CVodeSetJacFn(mem, jac), "Jacobian");
    check(CVodeSetMaxNumSteps(mem, 10000000), "step limit");
}

}  // namespace whirl::sim
