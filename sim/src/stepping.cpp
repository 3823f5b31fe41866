// Stepping and sampling of one System of simulate() (stepping.hpp): RK-Merson free or capped steps, CVODE BDF, or
// no integrator for blades without states. SimTK translation unit: no Eigen here.
#include "stepping.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <nvector/nvector_serial.h>

#include "cvode_run.hpp"

namespace whirl::sim {
// keep the using-directive inside the namespace (SimTK's generic operators must not reach fmt)
using namespace SimTK;

void sampleWithoutStates(PropellerSystem& b, const Sampling& out) {
    const double t_first = out.t_first, dt_out = out.dt_out;
    const int ns = out.ns;
    for (int i = 0; i < ns; ++i) {
        b.state.setTime(t_first + i * dt_out);
        b.system.prescribe(b.state);
        b.system.realize(b.state, Stage::Acceleration);
        out.sample(b.state, i);
    }
}

SimulationStats stepBdf(PropellerSystem& b, const HubMotion& motion, const SimSettings& set, double omega, const Sampling& out) {
    const double t_first = out.t_first, dt_out = out.dt_out;
    const int ns = out.ns;
    const std::vector<double>& br = motion.breaks;
    const double t_last = t_first + (ns - 1) * dt_out, eps = 1e-14 * std::max(1.0, t_last);
    std::size_t piece = 0;
    while (piece < br.size() && br[piece] <= b.state.getTime()) ++piece;
    b.setPiece(b.state, static_cast<int>(piece));
    State sc = b.state;
    CvodeRun cv;
    cv.system = &b.system;
    cv.s = &sc;
    cv.free = freeStates(b, set.eta_unit, omega);
    cv.init(b.state.getTime(), set.accuracy);
    N_Vector yout = N_VClone(cv.y);
    SimulationStats cv_stats;  // this run's CVODE counters, summed over the smooth pieces
    auto addCvodeStats = [&]() {
        long nst = 0, nfe = 0, nfels = 0, netf = 0;
        CVodeGetNumSteps(cv.mem, &nst);
        CVodeGetNumRhsEvals(cv.mem, &nfe);
        CVodeGetNumLinRhsEvals(cv.mem, &nfels);
        CVodeGetNumErrTestFails(cv.mem, &netf);
        cv_stats.steps += nst;
        cv_stats.attempts += nst + netf;
        cv_stats.realizations += nfe + nfels;
    };
    double t = b.state.getTime();
    long samples = 0;
    int i = 0;
    while (i < ns) {
        const double limit = piece < br.size() ? std::min(br[piece], t_last) : t_last;
        cv.check(CVodeSetStopTime(cv.mem, limit), "stop time");
        // the samples before the break from this piece (the one at the break starts the next piece),
        // up to and including the last sample at the end
        const bool end = limit >= t_last - eps;
        for (; i < ns && (t_first + i * dt_out < limit - eps || (end && t_first + i * dt_out <= limit + eps)); ++i) {
            const double ti = std::min(t_first + i * dt_out, limit);
            if (ti > t + eps) cv.check(CVode(cv.mem, ti, yout, &t, CV_NORMAL), "step");
            else cv.check(CVodeGetDky(cv.mem, ti, 0, yout), "interpolation");
            cv.load(ti, yout);
            out.sample(sc, i);
            ++samples;
        }
        if (i == ns) break;
        if (t < limit - eps) cv.check(CVode(cv.mem, limit, yout, &t, CV_NORMAL), "step to a break");
        ++piece;  // the next smooth piece of the motion starts afresh at the break
        b.setPiece(sc, static_cast<int>(piece));
        addCvodeStats();  // (CVodeReInit zeroes CVODE's counters)
        cv.check(CVodeReInit(cv.mem, t, yout), "restart at a break");
    }
    addCvodeStats();
    N_VDestroy(yout);
    SimulationStats stats;
    stats.steps = cv_stats.steps;
    stats.attempts = cv_stats.attempts;
    stats.realizations = cv_stats.realizations + cv.jac_rhs + samples;
    return stats;
}

namespace {
SimulationStats statsOf(const Integrator& integ) {
    SimulationStats s;
    s.steps = integ.getNumStepsTaken();
    s.attempts = integ.getNumStepsAttempted();
    s.realizations = integ.getNumRealizations();
    return s;
}
void add(SimulationStats& to, const SimulationStats& s) {
    to.steps += s.steps;
    to.attempts += s.attempts;
    to.realizations += s.realizations;
}
}  // namespace

SimulationStats stepCapped(PropellerSystem& b, const SimSettings& set, const Sampling& out) {
    const double t_first = out.t_first, dt_out = out.dt_out;
    const int ns = out.ns;
    RungeKuttaMersonIntegrator integ(b.system);
    integ.setAccuracy(set.accuracy);
    State s;  // a sample's state realized to Acceleration (allocated once, refilled from the integrator)
    auto sampleFrom = [&](const State& si, int i) {
        if (si.getSystemStage() >= Stage::Acceleration) return out.sample(si, i);
        if (s.getSystemStage() < Stage::Model) s = si;  // the first sample: allocate
        s.setTime(si.getTime());
        s.updY() = si.getY();
        b.system.realize(s, Stage::Acceleration);
        out.sample(s, i);
    };
    integ.setMaximumStepSize(dt_out);
    integ.setAllowInterpolation(false);  // step exactly to each sample
    integ.initialize(b.state);
    for (int i = 0; i < ns; ++i) {
        const double t = t_first + i * dt_out;
        while (integ.getTime() < t - 1e-14 * std::max(1.0, t)) integ.stepTo(t);
        sampleFrom(integ.getState(), i);
    }
    return statsOf(integ);
}

// Free stepping: the integrator's own steps (one per stepTo call), never past the next break of the
// motion, where the next smooth piece starts afresh; each sample from the cubic Hermite interpolant of
// the step containing it (the values and derivatives at the step's ends, as Simbody's own
// interpolation, without its copy of the whole State per sample), realized in one reused State.
SimulationStats stepFree(PropellerSystem& b, const HubMotion& motion, const SimSettings& set, const Sampling& out) {
    const double t_first = out.t_first, dt_out = out.dt_out;
    const int ns = out.ns;
    RungeKuttaMersonIntegrator integ(b.system);
    integ.setAccuracy(set.accuracy);
    SimulationStats stats;
    State s;  // a sample's state realized to Acceleration (allocated once, refilled from the integrator)
    const std::vector<double>& br = motion.breaks;
    const double t_last = t_first + (ns - 1) * dt_out, eps = 1e-14 * std::max(1.0, t_last);
    std::size_t piece = 0;
    while (piece < br.size() && br[piece] <= b.state.getTime()) ++piece;
    b.setPiece(b.state, static_cast<int>(piece));
    integ.setAllowInterpolation(false);
    integ.setReturnEveryInternalStep(true);
    integ.initialize(b.state);
    b.system.realize(integ.getState(), Stage::Acceleration);  // (no-op where the integrator has done it)
    double t0 = integ.getTime(), t1 = t0;
    Vector y0 = integ.getState().getY(), f0 = integ.getState().getYDot(), y1 = y0, f1 = f0, y;
    auto sampleAt = [&](int i) {
        const double t = t_first + i * dt_out;
        if (s.getSystemStage() < Stage::Model) s = integ.getState();  // the first sample: allocate
        if (std::abs(t - t1) <= eps) {
            y = y1;
        } else {  // cubic Hermite on [t0, t1]
            const double h = t1 - t0, th = (t - t0) / h, th2 = th * th, th3 = th2 * th;
            const double a0 = 2 * th3 - 3 * th2 + 1, a1 = -2 * th3 + 3 * th2, b0 = h * (th3 - 2 * th2 + th),
                         b1 = h * (th3 - th2);
            y.resize(y0.size());
            for (int k = 0; k < y0.size(); ++k) y[k] = a0 * y0[k] + a1 * y1[k] + b0 * f0[k] + b1 * f1[k];
        }
        s.setTime(t);
        s.updY() = y;
        b.system.prescribe(s);
        b.system.realize(s, Stage::Acceleration);
        out.sample(s, i);
    };
    int i = 0;
    while (i < ns) {
        while (i < ns && t_first + i * dt_out <= t1 + eps) sampleAt(i++);
        if (i == ns) break;
        const double limit = piece < br.size() ? std::min(br[piece], t_last) : t_last;
        integ.stepTo(limit);
        b.system.realize(integ.getState(), Stage::Acceleration);
        t0 = t1;
        y0 = y1;
        f0 = f1;
        t1 = integ.getTime();
        y1 = integ.getState().getY();
        f1 = integ.getState().getYDot();
        if (piece < br.size() && t1 >= br[piece] - eps) {
            // at the break: the samples before it from this step, then the next piece from this state (setting the
            // piece invalidates everything realized with the previous one)
            while (i < ns && t_first + i * dt_out < t1 - eps) sampleAt(i++);
            add(stats, statsOf(integ));
            integ.resetAllStatistics();
            State sb = integ.getState();
            ++piece;
            b.setPiece(sb, static_cast<int>(piece));
            if (s.getSystemStage() >= Stage::Model) b.setPiece(s, static_cast<int>(piece));  // the samples' state too
            integ.initialize(sb);
            b.system.realize(integ.getState(), Stage::Acceleration);
            t0 = t1 = integ.getTime();
            y0 = y1 = integ.getState().getY();
            f0 = f1 = integ.getState().getYDot();
        }
    }
    add(stats, statsOf(integ));
    return stats;
}

}  // namespace whirl::sim
