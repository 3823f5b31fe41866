// Shared test fixtures: the 2-DOF pylon of SPEC §4 (thesis Table 3.1, Fig. 3.1) and a test blade.
#pragma once

#include "whirl/flutter/model.hpp"
#include "whirl/flutter/propeller.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace whirl::flutter::test {

// SPEC §4: pivot a = 0.85 m behind the hub; K_theta = 1.37e5, K_psi = 1.66e5 N m/rad; I = 34.82 kg m^2;
// I_p = 6.69 kg m^2; Omega = 168.3 rad/s; rho = 1.255 kg/m^3; D = 2.5 m, 5 blades.
struct Pylon {
    static constexpr double a = 0.85, Ktheta = 1.37e5, Kpsi = 1.66e5, I = 34.82, Ip = 6.69;
    static constexpr double Omega = 168.3, rho = 1.255, R = 1.25;
    // Phi_hub = [theta: (0,0,-a,0,1,0), psi: (0,a,0,0,0,1)]
    static Mat6Xd phi() {
        Mat6Xd P = Mat6Xd::Zero(6, 2);
        P(kZ, 0) = -a;
        P(kTheta, 0) = 1.0;
        P(kY, 1) = a;
        P(kPsi, 1) = 1.0;
        return P;
    }
    static ModalModel structure() {
        ModalModel m;
        m.M = MatXd::Identity(2, 2) * I;
        m.K = MatXd::Zero(2, 2);
        m.K(0, 0) = Ktheta;
        m.K(1, 1) = Kpsi;
        return m;
    }
};

// A plausible turboprop blade for the tests (design choice of the tests, not the reference blade of
// models/): hub cut-out 0.25 m, linear taper of the chord 0.22 m -> 0.12 m, 41 stations.
inline HouboltReedParams testBlade(RotationSense sense, LiftLag lag) {
    HouboltReedParams p;
    p.n_blades = 5;
    p.radius = Pylon::R;
    p.omega_rot = Pylon::Omega;
    p.rho = Pylon::rho;
    p.sense = sense;
    p.lift_lag = lag;
    const int n = 41;
    for (int i = 0; i < n; ++i) {
        const double t = double(i) / (n - 1);
        p.r.push_back(0.25 + t * (Pylon::R - 0.25));
        p.chord.push_back(0.22 - 0.10 * t);
    }
    return p;
}

// The test blade as a propeller model file (`kind: propeller`) for the `model: hr` attachments of modal files, which
// flutter/ reads itself: 5 blades, R = 1.25 m, Omega = 168.3 rad/s, minus_x, lift slope 2 pi, operating.rho `rho`,
// two stations (r = 0.25 m, chord 0.22 m; r = 1.25 m, chord 0.12 m) so that the 41 Houbolt-Reed stations carry the
// linear taper of testBlade. A uniform untwisted blade at blade angle 0 (m = 1 kg/m, i_lag = 1e-3 kg m) has the polar
// inertia N (m (R^3 - r0^3) / 3 + i_lag (R - r0)) = 3.2342 kg m^2 about x_P; the hub adds the rest of the thesis'
// 3.597 kg m^2 (Table 3.2). Writes `file` and returns its path.
inline std::string writeTestPropellerFile(const std::filesystem::path& file, double rho = Pylon::rho) {
    constexpr double n = 5, r0 = 0.25, R = Pylon::R, m = 1.0, i_lag = 1e-3;
    const double blades = n * (m * (R * R * R - r0 * r0 * r0) / 3.0 + i_lag * (R - r0));
    const std::string section = "EA: 1.0e8, EI_flap: 1.0e4, EI_lag: 1.0e5, GJ: 1.0e4, GA_flap: 1.0e7, GA_lag: 1.0e7, "
                                "mass: 1.0, i_flap: 1.0e-4, i_lag: 1.0e-3";
    std::ofstream(file) << fmt::format(R"(kind: propeller
name: test-blade
propeller:
  n_blades: 5
  omega: {}
  hub: {{polar_inertia: {:.17g}}}
blade:
  stations:
    - {{r: 0.25, chord: 0.22, {}}}
    - {{r: 1.25, chord: 0.12, {}}}
aero:
  cl_alpha: {:.17g}
operating:
  rho: {}
)",
                                       Pylon::Omega, 3.597 - blades, section, section, 2.0 * kPi, rho);
    return file.string();
}

}  // namespace whirl::flutter::test
