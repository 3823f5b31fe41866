// The CVODE run of simulate() (StepPolicy::Bdf; private header of whirl_sim; SimTK types, never include next to
// Eigen): SUNDIALS CVODE's BDF method on the free states of a System whose carrier and hub are prescribed.
#pragma once

#include <string>

#include <Simbody.h>
#include <cvode/cvode.h>

#include "propeller_system.hpp"

namespace whirl::sim {

// CVODE (SUNDIALS 6) BDF on the free states (FreeStates) of a System whose carrier and hub are prescribed
// (StepPolicy::Bdf). The Newton matrix from a block-diagonal difference-quotient Jacobian: column k of every
// blade's block in one right-hand side (`block` evaluations per Jacobian instead of one per state).
struct CvodeRun {
    SUNContext ctx = nullptr;
    void* mem = nullptr;
    N_Vector y = nullptr;
    SUNMatrix A = nullptr;
    SUNLinearSolver ls = nullptr;
    const SimTK::MultibodySystem* system = nullptr;
    SimTK::State* s = nullptr;
    FreeStates free;
    long jac_rhs = 0;   // right-hand sides of the Jacobians
    std::string error;  // an exception thrown inside the right-hand side
    CvodeRun() = default;
    CvodeRun(const CvodeRun&) = delete;
    CvodeRun& operator=(const CvodeRun&) = delete;
    ~CvodeRun();
    // the state at time t with the free entries of v, prescribed and realized to Acceleration
    void load(double t, N_Vector v) const;
    static int rhs(sunrealtype t, N_Vector v, N_Vector vdot, void* user);
    // The block-diagonal Jacobian by forward differences, the increments those of CVODE's own dense difference
    // quotient (cvLsDenseDQJac), max(sqrt(uround) |x_j|, min_inc / w_j) with w the error weights, but at least
    // sqrt(uround) typ_j: the scaled chain states are deviations from the steady state, and an increment set by
    // them alone would vanish in the round-off of the joint angles themselves.
    static int jac(sunrealtype t, N_Vector v, N_Vector fv, SUNMatrix J, void* user, N_Vector tmp1, N_Vector tmp2,
                   N_Vector tmp3);
    void check(int flag, const char* what) const;
    // the relative and absolute tolerances = accuracy, on the scaled states (FreeStates)
    void init(double t0, double accuracy);
};

}  // namespace whirl::sim
