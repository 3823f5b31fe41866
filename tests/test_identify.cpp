// Transfer-matrix identification (issue 4): rigid rotor in vacuum against the analytic inertia and
// gyroscopic terms, and rigid blades with quasi-steady aerodynamics against independent quasi-steady
// strip-theory derivatives computed here.
// References: H = +M omega^2 for the rigid inertia (thesis Eq. 4.1); gyroscopic moments
// -/+ i omega I_p Omega between theta and psi (thesis Eq. 2.17); strip theory of thesis §3.1.1.
#include <gtest/gtest.h>

#include "reference_propeller.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <unistd.h>

#include <Eigen/Dense>

#include "whirl/error.hpp"
#include "whirl/identify/identify.hpp"
#include "whirl/identify/tm_set.hpp"
#include "whirl/tm/file.hpp"
#include "whirl/sim/modal_blade.hpp"

using namespace whirl;
using namespace whirl::sim;
using namespace whirl::identify;

namespace {
const PropellerDefinition& reference() { return whirl::test::referencePropeller(); }
// propeller mass, polar and transverse inertia about the hub centre (discretised rigid blades)
void rigidProps(const PropellerDefinition& p, double pitch075, double& m, double& Ip, double& It) {
    const whirl::test::RigidProps r = whirl::test::rigidProps(p, pitch075);
    m = r.m;
    Ip = r.I(0, 0);
    It = r.I(1, 1);
}
}  // namespace

TEST(Identify, TransferFunctionOfAKnownSystem) {
    // y = x'' of the raised-cosine pulse, sampled at cell midpoints: H = -omega^2. The pulse's acceleration
    // jumps at its edges; with samples on the edges the DFT would be off by O(dt) (6x at 0.6 Hz), with
    // midpoint samples the jumps fall between samples and the DFT is second-order accurate.
    const double T = 1.0 / 30, dt = T / 402;
    const int n = 402 * 50;
    std::vector<double> x(n), y(n);
    for (int i = 0; i < n; ++i) {
        const double t = (i + 0.5) * dt, w = 2 * kPi / T;
        x[i] = t < T ? 0.5 * (1 - std::cos(w * t)) : 0.0;
        y[i] = t < T ? 0.5 * w * w * std::cos(w * t) : 0.0;
    }
    std::vector<double> f;
    const auto H = transferFunction(y, x, dt, 30.0, &f);
    ASSERT_GT(f.size(), 10u);
    for (std::size_t k = 1; k < f.size(); ++k) {
        const double w = 2 * kPi * f[k];
        EXPECT_NEAR(H[k].real() / (-w * w), 1.0, 1e-4) << f[k];
        EXPECT_NEAR(H[k].imag() / (w * w), 0.0, 1e-4) << f[k];
    }
}

// The sampled DFT ratio of a raised cosine's acceleration to its displacement is -omega^2 only up to
// aliasing of the acceleration's slowly decaying spectrum (it jumps at the pulse edges): relative error
// ~ (omega dt)^2 / 24, 6.6e-4 at 30 Hz with the default 50 samples per width, 1e-5 with the thesis' 402. The
// Gaussian pulse is smooth (no aliasing) and meets 1e-4 at the default sampling.
TEST(Identify, RigidRotorInVacuumIsInertiaPlusGyroscopic) {
    for (int variant = 0; variant < 4; ++variant) {
        const RotationSense sense = variant % 2 ? RotationSense::PlusX : RotationSense::MinusX;
        PropellerDefinition p = reference();
        p.rotation = sense;
        IdentifySettings set;
        set.sim.blades = BladeModel::Rigid;
        set.sim.rho = 0.0;
        set.all_dofs = true;
        if (variant < 2) set.pulse.samples_per_width = 402;  // raised cosine at the thesis' resolution
        else set.pulse.shape = PulseShape::Gaussian;         // smooth pulse at the default 50 samples per width
        const double pitch = 30 * kDegToRad;
        const PointTM tm = identifyPoint(p, set, 50.0, pitch);
        double m, Ip, It;
        rigidProps(p, pitch, m, Ip, It);
        const double s = rotationSign(sense), Om = p.omega;
        double err = 0;
        for (std::size_t k = 1; k < tm.freq.size(); ++k) {
            const double w = 2 * kPi * tm.freq[k];
            Eigen::Matrix<std::complex<double>, 6, 6> A = Eigen::Matrix<std::complex<double>, 6, 6>::Zero();
            A(0, 0) = A(1, 1) = A(2, 2) = m * w * w;
            A(3, 3) = 0.0;  // spin about x is prescribed: a hub roll phi changes nothing (u = spin rate stays)
            A(4, 4) = A(5, 5) = It * w * w;
            A(4, 5) = std::complex<double>(0, -w * s * Om * Ip);  // My per psi
            A(5, 4) = std::complex<double>(0, w * s * Om * Ip);   // Mz per theta
            const double scale = std::max(It * w * w, w * Om * Ip);
            for (int i = 0; i < 6; ++i)
                for (int j : {1, 2, 4, 5}) err = std::max(err, std::abs(tm.at(k, i, j) - A(i, j)) / std::max(scale, m * w * w));
        }
        EXPECT_LT(err, 1e-4) << toString(sense) << " " << toString(set.pulse.shape);
        EXPECT_LT(tm.mirror_error, 1e-6) << "an axisymmetric rotor: z and psi columns are the turned y and theta columns";
        EXPECT_LT(tm.end_residual, 1e-6) << "no response left after the pulse in vacuum";
    }
}

// A vacuum identification (rho = 0: the propeller's mass and inertia terms of the flutter equation, verification rung 2
// of the design: H = +M w^2 (thesis Eq. 4.1) and the gyroscopic -/+ i w s Omega I_p (Eq. 2.17)) is a valid TM file:
// written and read back (refused before: "attribute rho_kg_m3 must be finite and > 0", after every simulation had
// run). The linear method (no pulse, within 1e-8 of the analytic terms, tests/test_linear_tm.cpp) over two speeds;
// the file holds exactly the identified numbers. Negative or non-finite densities stay errors, found before any
// simulation.
TEST(Identify, VacuumTmOfRigidBladesIsInertiaPlusGyroscopicAndRoundTripsThroughTheFile) {
    ConfigSpec c;
    c.name = "vacuum";
    c.model_file = WHIRL_SOURCE_DIR "/models/propeller.yaml";
    c.prop = reference();
    c.set.method = TmMethod::Linear;
    c.set.sim.blades = BladeModel::Rigid;
    c.set.sim.rho = 0.0;
    c.pitch_075 = 30 * kDegToRad;
    c.v = {50.0, 100.0};
    EXPECT_NO_THROW(checkConfig(c));
    std::vector<PointTM> pts;
    for (std::size_t iv = 0; iv < c.v.size(); ++iv) pts.push_back(identifyConfigPoint(c, iv));
    const whirl::tm::TransferMatrixSet t = assembleTmSet(c, pts);
    const std::string file = (std::filesystem::temp_directory_path() / ("whirl_vacuum_tm_" + std::to_string(::getpid()) + ".h5")).string();
    whirl::tm::writeTmFile(file, t);
    const whirl::tm::TransferMatrixSet r = whirl::tm::readTmFile(file);
    std::filesystem::remove(file);
    EXPECT_EQ(r.rho, 0.0);
    EXPECT_EQ(r.V, t.V);
    EXPECT_EQ(r.freq, t.freq);
    EXPECT_EQ(r.H, t.H) << "the file holds exactly the identified TM";
    double m, Ip, It;
    rigidProps(c.prop, c.pitch_075, m, Ip, It);
    const double s = rotationSign(c.prop.rotation), Om = c.prop.omega;
    double err = 0;
    for (std::size_t iv = 0; iv < r.nV(); ++iv)
        for (std::size_t k = 1; k < r.nf(); ++k) {
            const double w = 2 * kPi * r.freq[k];
            Eigen::Matrix<std::complex<double>, 6, 6> A = Eigen::Matrix<std::complex<double>, 6, 6>::Zero();
            A(1, 1) = A(2, 2) = m * w * w;
            A(4, 4) = A(5, 5) = It * w * w;
            A(4, 5) = std::complex<double>(0, -w * s * Om * Ip);  // My per psi
            A(5, 4) = std::complex<double>(0, w * s * Om * Ip);   // Mz per theta
            const double scale = std::max({It * w * w, w * Om * Ip, m * w * w});
            for (int i = 0; i < 6; ++i)
                for (int j : {1, 2, 4, 5}) err = std::max(err, std::abs(r.at(iv, k, i, j) - A(i, j)) / scale);
        }
    EXPECT_LT(err, 1e-8) << "vacuum TM against the analytic inertia and gyroscopic terms";
    for (double bad : {-1.0, double(NAN)}) {
        ConfigSpec b = c;
        b.set.sim.rho = bad;
        try {
            checkConfig(b);
            ADD_FAILURE() << "density " << bad << " accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("rho_kg_m3 must be finite and >= 0"), std::string::npos) << e.what();
        }
    }
    ConfigSpec trimmed = c;  // a trim needs air: refused before it is attempted
    trimmed.trim = "windmill";
    EXPECT_THROW(checkConfig(trimmed), Error);
}

// An implausible input (omega typed in rpm: helical tip Mach 5.9, propeller/plausibility.hpp) is recorded in the TM file's
// operations, so the warning travels with the TM (whirl flutter repeats it, tests/flutter/test_tm_checks.cpp).
TEST(Identify, ImplausibleInputsAreRecordedInTheTmFile) {
    ConfigSpec c;
    c.name = "rpm";
    c.prop = reference();
    c.prop.omega *= 30 / kPi;
    c.set.method = TmMethod::Linear;
    c.set.sim.blades = BladeModel::Rigid;
    c.set.sim.rho = 0.0;
    c.pitch_075 = 30 * kDegToRad;
    c.v = {100.0};
    const whirl::tm::TransferMatrixSet t = assembleTmSet(c, {identifyConfigPoint(c, 0)});
    int found = 0;
    for (const std::string& op : t.operations)
        if (op.rfind(whirl::tm::kInputWarning, 0) == 0 && op.find("key 'propeller.omega'") != std::string::npos) ++found;
    EXPECT_EQ(found, 1);
    ConfigSpec ok = c;
    ok.prop = reference();
    for (const std::string& op : assembleTmSet(ok, {identifyConfigPoint(ok, 0)}).operations)
        EXPECT_NE(op.rfind(whirl::tm::kInputWarning, 0), 0u) << op;
}

// Thesis §3.1.2: m_scale scales the blade mass while the rotor's polar inertia stays nominal (keep_polar_inertia):
// the rigid rotor in vacuum then shows the scaled mass (+M w^2) and the NOMINAL gyroscopic coupling i w Ip Omega.
TEST(Identify, MassScaleKeepsThePolarInertiaOfTheGyroscopicTerms) {
    PropellerDefinition p = reference();
    const double pitch = 30 * kDegToRad;
    double m1, Ip1, It1;
    rigidProps(p, pitch, m1, Ip1, It1);
    p.blade.m_scale = 2.0;
    ASSERT_TRUE(p.keep_polar_inertia);
    double m2, Ip2, It2;
    rigidProps(p, pitch, m2, Ip2, It2);
    ASSERT_NEAR(m2, 2 * m1, 1e-9 * m1);
    IdentifySettings set;
    set.sim.blades = BladeModel::Rigid;
    set.sim.rho = 0.0;
    set.pulse.shape = PulseShape::Gaussian;
    const PointTM tm = identifyPoint(p, set, 50.0, pitch);
    const double s = rotationSign(p.rotation), Om = p.omega;
    for (std::size_t k = 1; k < tm.freq.size(); ++k) {
        const double w = 2 * kPi * tm.freq[k];
        EXPECT_NEAR(tm.at(k, 1, 1).real(), m2 * w * w, 1e-4 * m2 * w * w) << tm.freq[k];
        EXPECT_NEAR(tm.at(k, 5, 4).imag(), w * s * Om * Ip1, 1e-4 * w * Om * Ip1) << "nominal polar inertia, f = " << tm.freq[k];
    }
}

namespace {
// Independent quasi-steady strip theory: mean hub loads (P) of the rigid propeller with the hub tilted by
// theta about y and moving with lateral velocity vy, averaged over the blade azimuth.
Eigen::Matrix<double, 6, 1> meanLoads(const PropellerDefinition& p, double V, double pitch075, double rho, double theta,
                                      double vy) {
    const auto& st = p.blade.stations;
    auto lin = [&](double r, auto get) { return whirl::test::stationLinear(p, r, get); };
    const double R = st.back().r, r0 = st.front().r, dr = (R - r0) / p.aero.n_strips;
    const double coll = pitch075 - lin(0.75 * R, [](const Station& s) { return s.twist; });
    const Eigen::Matrix3d Ry = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d vair = Ry.transpose() * Eigen::Vector3d(-V, 0, 0) - Eigen::Vector3d(0, vy, 0);  // hub frame
    Eigen::Matrix<double, 6, 1> L = Eigen::Matrix<double, 6, 1>::Zero();
    const int npsi = 720;
    for (int a = 0; a < npsi; ++a) {
        const double psi = 2 * kPi * a / npsi;
        const Eigen::Vector3d e1(0, std::cos(psi), std::sin(psi)), e3(-1, 0, 0), e2 = e3.cross(e1);
        for (int i = 0; i < p.aero.n_strips; ++i) {
            const double r = r0 + (i + 0.5) * dr, c = lin(r, [](const Station& s) { return s.chord; });
            const double beta = coll + lin(r, [](const Station& s) { return s.twist; });
            const double ac = (lin(r, [](const Station& s) { return s.pitch_axis; }) - 0.25) * c;
            const Eigen::Vector3d s2 = std::cos(beta) * e2 - std::sin(beta) * e3, s3 = std::sin(beta) * e2 + std::cos(beta) * e3;
            const Eigen::Vector3d pt = r * e1 + ac * s2;
            const Eigen::Vector3d w = vair - (-p.omega * Eigen::Vector3d::UnitX()).cross(pt);
            const double w2 = w.dot(s2), w3 = w.dot(s3), W2 = w2 * w2 + w3 * w3, W = std::sqrt(W2);
            const double alpha = std::atan2(-w3, -w2);
            const double cl = std::clamp(p.aero.cl_alpha * alpha, -p.aero.cl_max, p.aero.cl_max);
            const Eigen::Vector3d what = (w2 * s2 + w3 * s3) / W, lift = (w2 * s3 - w3 * s2) / W;
            const Eigen::Vector3d F = 0.5 * rho * W2 * c * dr * (cl * lift + p.aero.cd_min * what);
            L.head<3>() += F;
            L.tail<3>() += pt.cross(F);
        }
    }
    return L * (static_cast<double>(p.n_blades) / npsi);
}
}  // namespace

TEST(Identify, RigidBladesLowFrequencyLimitMatchesQuasiSteadyDerivatives) {
    // With rigid blades and quasi-steady strips the loads follow the instantaneous hub attitude and velocity:
    // at low frequency H(:, theta) -> K_theta (tilt stiffness) and Im H(:, y) / omega -> D_y (lateral
    // damping), both computed here by central differences of the azimuth-averaged strip loads.
    const PropellerDefinition& p = reference();
    const double V = 142.0, pitch = 40 * kDegToRad, rho = 1.255;
    IdentifySettings set;
    set.sim.blades = BladeModel::Rigid;
    set.sim.rho = rho;
    const PointTM tm = identifyPoint(p, set, V, pitch);
    const double h = 1e-4;
    const Eigen::Matrix<double, 6, 1> Kth = (meanLoads(p, V, pitch, rho, h, 0) - meanLoads(p, V, pitch, rho, -h, 0)) / (2 * h);
    const Eigen::Matrix<double, 6, 1> Dy = (meanLoads(p, V, pitch, rho, 0, h) - meanLoads(p, V, pitch, rho, 0, -h)) / (2 * h);
    double m, Ip, It;
    rigidProps(p, pitch, m, Ip, It);
    const std::size_t k = 1;  // lowest non-zero bin, ~0.6 Hz
    const double w = 2 * kPi * tm.freq[k];
    // remove the rigid inertia (small at this frequency): H = K + i w D + M w^2
    const double kscale = std::max(std::abs(Kth[2]), std::abs(Kth[4]));
    for (int i : {2, 4}) {  // Fz and My per theta: the main aerodynamic stiffness terms
        const double inertia = (i == 4) ? It * w * w : 0.0;
        EXPECT_NEAR(tm.at(k, i, 4).real() - inertia, Kth[i], 0.02 * kscale) << "row " << i;
    }
    const double dscale = std::max(std::abs(Dy[1]), std::abs(Dy[5]));
    for (int i : {1, 5}) EXPECT_NEAR(tm.at(k, i, 1).imag() / w, Dy[i], 0.02 * dscale) << "row " << i;
    EXPECT_GT(kscale, 100.0);
    EXPECT_LT(tm.end_residual, 0.01);
    // the stored quality metric: zero-frequency bin vs Whirl's own quasi-static tilt stiffness (frozen hub tilt in
    // the Simbody model, averaged over a blade passage) -- the same limit reached by a static calculation
    ASSERT_GE(tm.low_frequency_error, 0.0);
    EXPECT_LT(tm.low_frequency_error, 0.005);
    for (int i : {2, 4}) EXPECT_NEAR(tm.at(0, i, 4).real(), Kth[i], 0.02 * kscale) << "zero-frequency bin, row " << i;
}

// A rotor with 1 or 2 blades has azimuth-periodic hub loads (thesis §2.3.2: the time-invariance of the linear
// hub loads needs N >= 3 axisymmetric blades), so identification must refuse it rather than return a TM.
TEST(Identify, RefusesRotorsWithFewerThanThreeBlades) {
    for (int n : {1, 2}) {
        PropellerDefinition p = reference();
        p.n_blades = n;
        IdentifySettings set;
        set.sim.blades = BladeModel::Rigid;
        set.all_dofs = true;
        set.axial = true;
        try {
            identifyPoint(p, set, 50.0, 30 * kDegToRad);
            ADD_FAILURE() << n << " blades: identified without complaint";
        } catch (const whirl::Error& e) {
            EXPECT_NE(std::string(e.what()).find("periodic"), std::string::npos) << e.what();
        }
    }
}
