// Unsteady strip lift (option): R.T. Jones' two-state approximation of the Wagner function reproduces
// Theodorsen's lift-deficiency function C(k) for a harmonically pitching strip.
// References: Theodorsen, NACA Report 496 (1935): C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n;
// Jones, R.T., NACA Report 681 (1940): phi(s) = 1 - 0.165 e^{-0.0455 s} - 0.335 e^{-0.3 s} (SPEC §6);
// the Jones fit is within about 0.01 of C(k) (Bisplinghoff, Ashley & Halfman, Aeroelasticity, 1955, §5-6).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "whirl/propeller/model_file.hpp"
#include "whirl/sim/aero.hpp"
#include "whirl/sim/propeller_sim.hpp"

using namespace whirl;
using namespace whirl::sim;

namespace {
std::complex<double> theodorsen(double k) {
    const std::complex<double> H0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
    const std::complex<double> H1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
    return H1 / (H1 + std::complex<double>(0, 1) * H0);
}
}  // namespace

TEST(UnsteadyLift, JonesWagnerStripReproducesTheodorsen) {
    const double W = 120.0, b = 0.08;  // strip speed (m/s) and half chord (m)
    for (double k : {0.02, 0.05, 0.1, 0.2, 0.5, 1.0}) {
        const double w = k * W / b, T = 2 * kPi / w, dt = T / 2000;
        const double alpha0 = 0.01;
        // integrate the lag states (RK4) for a harmonic angle of attack, then fit alpha_eff over the last cycles
        double a[2] = {0, 0};
        auto alpha = [&](double t) { return alpha0 * std::sin(w * t); };
        const int ncyc = 400, nstep = ncyc * 2000;
        std::complex<double> fit = 0;
        const int nfit = 2000 * 20;
        for (int i = 0; i < nstep; ++i) {
            const double t = i * dt;
            if (i >= nstep - nfit) {
                const double ae = JonesWagner::effectiveAlpha(alpha(t), a);
                fit += ae * std::exp(std::complex<double>(0, -w * t));
            }
            double k1[2], k2[2], k3[2], k4[2], y[2];
            JonesWagner::derivatives(alpha(t), W, b, a, k1);
            for (int j = 0; j < 2; ++j) y[j] = a[j] + 0.5 * dt * k1[j];
            JonesWagner::derivatives(alpha(t + 0.5 * dt), W, b, y, k2);
            for (int j = 0; j < 2; ++j) y[j] = a[j] + 0.5 * dt * k2[j];
            JonesWagner::derivatives(alpha(t + 0.5 * dt), W, b, y, k3);
            for (int j = 0; j < 2; ++j) y[j] = a[j] + dt * k3[j];
            JonesWagner::derivatives(alpha(t + dt), W, b, y, k4);
            for (int j = 0; j < 2; ++j) a[j] += dt / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
        }
        // alpha = alpha0 sin(wt) = Im(alpha0 e^{iwt}); the fitted complex amplitude of alpha_eff relative to it
        const std::complex<double> ratio = (2.0 * fit / static_cast<double>(nfit)) / std::complex<double>(0, -alpha0);
        const std::complex<double> ik(0, k);
        const std::complex<double> cj = 1.0 - JonesWagner::A1 * ik / (ik + JonesWagner::b1) - JonesWagner::A2 * ik / (ik + JonesWagner::b2);
        EXPECT_NEAR(std::abs(ratio - cj), 0.0, 2e-4) << "k " << k;                   // the model is the Jones fit
        EXPECT_NEAR(std::abs(ratio - theodorsen(k)), 0.0, 0.015) << "k " << k;      // which approximates C(k)
    }
    EXPECT_NEAR(std::abs(theodorsen(0.1) - std::complex<double>(0.832, -0.172)), 0.0, 2e-3);  // tabulated value
}

TEST(UnsteadyLift, SteadyStateUnchangedAndLiftLagsUnderMotion) {
    const PropellerDefinition p = propeller::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    SimSettings qs;
    qs.blades = BladeModel::Rigid;
    qs.v = 142.0;
    qs.pitch_075 = 42 * kDegToRad;
    SimSettings us = qs;
    us.unsteady_lift = true;
    PropellerSimulation a(p, qs), b(p, us);
    const SteadyState sa = a.solveSteady(), sb = b.solveSteady();
    EXPECT_NEAR(sb.thrust, sa.thrust, 1e-9 * std::abs(sa.thrust));  // in steady flow alpha_eff = alpha
    // harmonic axial hub motion at 20 Hz: the unsteady thrust response is smaller than the quasi-steady one
    // (|C(k)| < 1 at the strips' k = omega b / W ~ 0.02 ... 0.06) and still of the same sign
    std::array<double, 6> amp{}, f{}, ph{};
    amp[0] = 1e-3;
    f[0] = 20.0;
    const HubMotion hm = HubMotion::harmonic(amp, f, ph);
    const auto ra = a.simulate(hm, 0.3, 2.5e-4), rb = b.simulate(hm, 0.3, 2.5e-4);
    double pa = 0, pb = 0;
    for (std::size_t i = ra.size() / 2; i < ra.size(); ++i) {
        pa = std::max(pa, std::abs(ra[i].load[0] - sa.thrust));
        pb = std::max(pb, std::abs(rb[i].load[0] - sb.thrust));
    }
    EXPECT_LT(pb, pa);
    EXPECT_GT(pb, 0.8 * pa);
}
