// Verification rung "TM vs HR" in the Houbolt-Reed limit (Houbolt & Reed 1962; thesis Eq. 2.16-2.19, App. A.1; the
// derivation in frame P in flutter/src/houbolt_reed.cpp): rigid blades, quasi-steady strips, no drag (cd_min 0) and no
// steady loading (each strip set at its inflow angle atan(V / (Omega r)) at the speed of the test, so C_L = 0 on every
// strip at the trim). Then the rigid rotor's identified TM, with its mass and gyroscopic terms removed (H = +M w^2,
// thesis Eq. 4.1; -/+ i w s Omega I_p, Eq. 2.17), equals HR's quasi-steady K + i w D (LiftLag::None) over the whole band:
// for N >= 3 blades the linear hub loads of a rigid rotor in axial flow are exactly time-invariant, and with no steady
// lift the strip theory of the Simbody model (sim/aero.hpp: lift on the in-plane relative wind, its spanwise part
// ignored) linearises to HR's strip lift dL = 1/2 rho c a (V dU_T - Omega r dU_P) along the steady lift direction.
//
// The propeller of the test is built with the model file's own keys (kind: propeller): the reference propeller's
// planform, mass and stiffness at stations on the root, the 12 strip midpoints and the tip, so that the linearly
// interpolated twist is exactly the inflow angle at every strip midpoint; the pitch axis at the quarter chord (the
// aerodynamic centre: no chordwise offset of the strip forces) and no centre-of-mass offsets. HR integrates by the
// trapezoid rule over its stations; given the strip midpoints plus one zero-chord station a strip width beyond each
// end, its weights are the strip widths, the Simbody model's midpoint rule: the two quadratures are the same sum, so
// the comparison has no discretisation error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "reference_propeller.hpp"
#include "whirl/flutter/propeller.hpp"
#include "whirl/identify/identify.hpp"
#include "whirl/propeller/model_file.hpp"

using namespace whirl;
using namespace whirl::identify;
using cd = std::complex<double>;

namespace {

constexpr double kV = 100.0;  // m/s: the speed at which every strip sits at its inflow angle

// The HR-limit propeller (see above) for rotation sense `sense`, as a model file text.
propeller::PropellerDefinition hrLimitPropeller(RotationSense sense) {
    const propeller::PropellerDefinition& ref = whirl::test::referencePropeller();
    const double r0 = ref.blade.rootRadius(), R = ref.blade.tipRadius();
    const int ns = ref.aero.n_strips;
    const double w = (R - r0) / ns;
    std::vector<double> radii{r0};
    for (int i = 0; i < ns; ++i) radii.push_back(r0 + (i + 0.5) * w);
    radii.push_back(R);
    auto at = [&](double r, double propeller::Station::*f) { return whirl::test::stationLinear(ref, r, [&](const propeller::Station& s) { return s.*f; }); };
    std::string st;
    for (double r : radii) {
        const double phi = std::atan2(kV, ref.omega * r) * kRadToDeg;  // inflow angle (deg)
        st += fmt::format(
            "    - {{r: {:.17g}, chord: {:.17g}, twist: {:.17g}, pitch_axis: 0.25, EA: {:.17g}, EI_flap: {:.17g}, EI_lag: {:.17g}, "
            "GJ: {:.17g}, GA_flap: {:.17g}, GA_lag: {:.17g}, mass: {:.17g}, i_flap: {:.17g}, i_lag: {:.17g}}}\n",
            r, at(r, &propeller::Station::chord), phi, at(r, &propeller::Station::EA), at(r, &propeller::Station::EI_flap), at(r, &propeller::Station::EI_lag),
            at(r, &propeller::Station::GJ), at(r, &propeller::Station::GA_flap), at(r, &propeller::Station::GA_lag), at(r, &propeller::Station::mass),
            at(r, &propeller::Station::i_flap), at(r, &propeller::Station::i_lag));
    }
    const std::string text = fmt::format(
        "kind: propeller\nname: hr-limit\npropeller:\n  n_blades: {}\n  rotation: {}\n  omega: {:.17g}\nblade:\n  stations:\n{}"
        "aero:\n  n_strips: {}\n  cl_alpha: {:.17g}\n  cl_max: 1.5\n  cd_min: 0\n",
        ref.n_blades, toString(sense), ref.omega, st, ns, ref.aero.cl_alpha);
    return *propeller::parseModelText(text, "hr-limit.yaml").propeller;
}

// HR's quasi-steady propeller with the same strips (the trapezoid over midpoints and two zero-chord end stations)
flutter::HouboltReedPropeller hrOf(const propeller::PropellerDefinition& p, double rho) {
    const double r0 = p.blade.rootRadius(), R = p.blade.tipRadius();
    const int ns = p.aero.n_strips;
    const double w = (R - r0) / ns;
    flutter::HouboltReedParams h;
    h.n_blades = p.n_blades;
    h.omega_rot = p.omega;
    h.rho = rho;
    h.lift_slope = p.aero.cl_alpha;
    h.lift_lag = flutter::LiftLag::None;
    h.sense = p.rotation;
    h.r.push_back(r0 - 0.5 * w);
    h.chord.push_back(0.0);
    for (int i = 0; i < ns; ++i) {
        h.r.push_back(r0 + (i + 0.5) * w);
        h.chord.push_back(p.blade.chordAt(h.r.back()));
    }
    h.r.push_back(R + 0.5 * w);
    h.chord.push_back(0.0);
    h.radius = h.r.back();  // the normalisation radius does not enter K and D
    return flutter::HouboltReedPropeller(h);
}

// The analytic rigid mass and gyroscopic terms of the simulated blades (all six DOFs), [nf][6][6]
std::vector<cd> inertiaTerms(const propeller::PropellerDefinition& p, double pitch, const std::vector<double>& freq) {
    const whirl::test::RigidProps rp = whirl::test::rigidProps(p, pitch);
    const double m = rp.m, Ip = rp.I(0, 0), It = rp.I(1, 1), s = rotationSign(p.rotation), Om = p.omega;
    std::vector<cd> H(freq.size() * 36, 0.0);
    for (std::size_t k = 0; k < freq.size(); ++k) {
        const double w = 2 * kPi * freq[k];
        auto h = [&](int i, int j) -> cd& { return H[(k * 6 + i) * 6 + j]; };
        h(0, 0) = h(1, 1) = h(2, 2) = m * w * w;
        h(3, 3) = Ip * w * w;
        h(4, 4) = h(5, 5) = It * w * w;
        h(4, 5) = cd(0, -w * s * Om * Ip);
        h(5, 4) = cd(0, w * s * Om * Ip);
    }
    return H;
}

// a - b, entry by entry
std::vector<cd> minus(std::vector<cd> a, const std::vector<cd>& b) {
    for (std::size_t q = 0; q < a.size(); ++q) a[q] -= b[q];
    return a;
}
std::vector<cd> aerodynamicPart(const PointTM& tm, const propeller::PropellerDefinition& p, double pitch) {
    return minus(tm.H, inertiaTerms(p, pitch, tm.freq));
}

std::vector<cd> hrTm(const flutter::HouboltReedPropeller& hr, const std::vector<double>& freq) {
    std::vector<cd> H(freq.size() * 36);
    for (std::size_t k = 0; k < freq.size(); ++k) {
        const flutter::Mat6c h = hr.H(kV, 2 * kPi * freq[k]);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) H[(k * 6 + i) * 6 + j] = h(i, j);
    }
    return H;
}
}  // namespace

// The linear method (no pulse: the only errors are the central differences of the linearisation and round-off).
TEST(HrLimit, RigidQuasiSteadyTmWithoutDragAndSteadyLiftEqualsHoubolt_Reed) {
    for (RotationSense sense : {RotationSense::MinusX, RotationSense::PlusX}) {
        const propeller::PropellerDefinition p = hrLimitPropeller(sense);
        const double pitch = p.blade.twistAt(0.75 * p.tipRadius());  // collective 0: each strip at its twist
        IdentifySettings set;
        set.method = TmMethod::Linear;
        set.sim.blades = sim::BladeModel::Rigid;
        set.sim.rho = 1.255;
        set.all_dofs = true;
        const PointTM tm = identifyPoint(p, set, kV, pitch);
        // no steady loading: every strip at zero lift, no drag
        EXPECT_LT(tm.steady.max_abs_cl, 1e-12);
        EXPECT_LT(std::abs(tm.steady.thrust), 1e-9);
        EXPECT_LT(std::abs(tm.steady.torque), 1e-9);
        const std::vector<cd> Ha = aerodynamicPart(tm, p, pitch), Hhr = hrTm(hrOf(p, set.sim.rho), tm.freq);
        double dev = 0;
        for (int j : {1, 2, 4, 5}) dev = std::max(dev, tmColumnDeviation(Ha, Hhr, tm.freq, j));
        // HR leaves out x and phi; the rotor couples them with no lateral DOF (axisymmetry)
        double cross = 0, big = 0;
        for (std::size_t k = 0; k < tm.freq.size(); ++k)
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) {
                    const bool axial_i = i == 0 || i == 3, axial_j = j == 0 || j == 3;
                    big = std::max(big, std::abs(Ha[(k * 6 + i) * 6 + j]));
                    if (axial_i != axial_j) cross = std::max(cross, std::abs(Ha[(k * 6 + i) * 6 + j]));
                }
        std::printf("%s: TM - (M w^2 + gyroscopic) vs HR K + i w D, 0..%g Hz: %.3g of each column's largest entry; "
                    "axial-lateral coupling %.3g of the largest entry\n",
                    toString(sense), tm.freq.back(), dev, cross / big);
        // the stiffness parts agree to ~1e-11; the damping parts (the rate columns) to ~1e-8: the linearisation's
        // central differences step the hub rates by 1e-6 m/s and rad/s, which changes the strips' relative wind of up to
        // W = sqrt(V^2 + (Omega R)^2) = 232 m/s by 1e-6 m/s, so their round-off is ~eps W / h = 5e-8 of a rate derivative
        EXPECT_LT(dev, 1e-7) << toString(sense);
        EXPECT_LT(cross / big, 1e-7) << toString(sense);
    }
}

// The pulse method (the thesis' method: y and theta pulses, z and psi mirrored) in the same limit. At the default
// pulse (raised cosine, 50 samples per width, amplitude 5e-4) the whole TM lies within 1e-3 of each column's largest
// entry of HR + the inertia terms, the pulse method's accuracy against the linear method (README "Linear TMs"): 1.7e-4
// (y, z) and 2.5e-4 (theta, psi) measured. The aerodynamic part alone is much smaller than the inertia at 30 Hz, so
// relative to it the same error is 2.3e-3 and 1.2e-3; it is the pulse's (the raised cosine's aliasing (w dt)^2 / 24 on the
// inertia terms, the non-linearity at the pulse amplitude) and shrinks as they are refined: with 402 samples per width
// (the thesis' resolution) and a fifth of the amplitude the aerodynamic part lies within 1.1e-4 of HR's, 20 times closer.
TEST(HrLimit, PulseTmConvergesToHoubolt_Reed) {
    const propeller::PropellerDefinition p = hrLimitPropeller(RotationSense::MinusX);
    const double pitch = p.blade.twistAt(0.75 * p.tipRadius());
    IdentifySettings set;
    set.sim.blades = sim::BladeModel::Rigid;
    set.sim.rho = 1.255;
    IdentifySettings fine = set;
    fine.pulse.samples_per_width = 402;
    fine.pulse.amplitude = 1e-4;
    const PointTM tm = identifyPoint(p, set, kV, pitch), tf = identifyPoint(p, fine, kV, pitch);
    const flutter::HouboltReedPropeller hr = hrOf(p, set.sim.rho);
    const std::vector<cd> Hhr = hrTm(hr, tm.freq), In = inertiaTerms(p, pitch, tm.freq);
    std::vector<cd> full = Hhr;
    for (std::size_t q = 0; q < full.size(); ++q) full[q] += In[q];
    double whole = 0, aero = 0, aero_fine = 0;
    for (int j : {1, 2, 4, 5}) {
        whole = std::max(whole, tmColumnDeviation(tm.H, full, tm.freq, j));
        aero = std::max(aero, tmColumnDeviation(minus(tm.H, In), Hhr, tm.freq, j));
        aero_fine = std::max(aero_fine, tmColumnDeviation(aerodynamicPart(tf, p, pitch), hrTm(hr, tf.freq), tf.freq, j));
    }
    std::printf("pulse TM vs HR K + i w D + inertia, 0..%g Hz: %.3g of each column's largest entry; its aerodynamic part vs "
                "HR: %.3g (50 samples per width, amplitude 5e-4), %.3g (402, 1e-4)\n",
                tm.freq.back(), whole, aero, aero_fine);
    EXPECT_LT(whole, 1e-3);
    EXPECT_LT(aero_fine, 2e-4);
    EXPECT_LT(aero_fine, 0.1 * aero) << "the difference is the pulse's: it shrinks as the pulse is refined";
}
