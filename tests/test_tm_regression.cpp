// Regression of the identified TM against stored reference TMs computed with the integration settings of
// the code before free stepping (step capped at the output interval, a stop at every sample; the
// identification of the thesis §3.1.2, Table 3.3 pulse). The integrator settings are numerics, not physics: a
// faster setting must leave the TM unchanged within 1e-4 of each column's largest entry over 0..30 Hz.
//
// The reference file tests/data/tm_reference.csv was written by this program,
//     build/tests/test_tm_regression --write-reference tests/data/tm_reference.csv
// from the code of main before free stepping (commit f50c1f9); the flag now runs the capped step policy at
// accuracy 1e-6 (capped()), which reproduces it to round-off (CappedStepsReproduceTheReference below).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "reference_propeller.hpp"
#include "whirl/identify/identify.hpp"

using namespace whirl;
using namespace whirl::identify;

namespace {
const char* kReferenceFile = WHIRL_SOURCE_DIR "/tests/data/tm_reference.csv";
const double kV = 142.0, kPitch = 41 * kDegToRad;  // m/s, rad: the reference propeller near its design point
const int kCols[2] = {1, 4};                        // the identified columns (y, theta); z, psi are mirrored

struct Case {
    const char* name;
    IdentifySettings set;
};

// The cases: modal blades with 3 and 6 modes (default pulse, 50 widths), 3 modes with Jones' unsteady lift
// (26 widths), chain blades of 12 segments (12 widths, the chain-vs-modal test's record).
std::vector<Case> cases() {
    std::vector<Case> out;
    IdentifySettings m3;
    m3.sim.blades = sim::BladeModel::Modal;
    m3.sim.n_modes = 3;
    out.push_back({"modal3", m3});
    IdentifySettings m6 = m3;
    m6.sim.n_modes = 6;
    out.push_back({"modal6", m6});
    IdentifySettings ul = m3;
    ul.sim.unsteady_lift = true;
    ul.pulse.record_widths = 26;
    out.push_back({"modal3_unsteady", ul});
    IdentifySettings ch;
    ch.sim.blades = sim::BladeModel::Chain;
    ch.sim.n_segments = 12;
    ch.pulse.record_widths = 12;
    out.push_back({"chain12", ch});
    return out;
}

// The identification before free stepping: a reference run without pulse, steps capped at the sample interval,
// accuracy 1e-6; chain blades at 1e-8,
// where their TM has converged (capped steps at 1e-6 leave it 1.9e-4 of the theta column's maximum from the
// converged one, free steps at 1e-8 agree with capped steps at 1e-8 to < 1e-6: the chain's joint angles are
// unscaled states, see identify::identificationAccuracy).
Case capped(Case c) {
    c.set.reference_run = true;
    c.set.sim.step = sim::StepPolicy::Capped;
    c.set.sim.accuracy = c.set.sim.blades == sim::BladeModel::Chain ? 1e-8 : 1e-6;
    return c;
}

struct Tm {
    std::vector<double> freq;                               // Hz
    std::map<int, std::vector<std::complex<double>>> col;  // column j -> [f][row i]
};

Tm identified(const Case& c) {
    const PointTM p = identifyPoint(whirl::test::referencePropeller(), c.set, kV, kPitch);
    Tm t;
    t.freq = p.freq;
    for (int j : kCols)
        for (std::size_t k = 0; k < p.freq.size(); ++k)
            for (int i = 0; i < 6; ++i) t.col[j].push_back(p.at(k, i, j));
    return t;
}

std::map<std::string, Tm> readReference() {
    std::ifstream in(kReferenceFile);
    if (!in) throw std::runtime_error(std::string("cannot open ") + kReferenceFile);
    std::map<std::string, Tm> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("case,", 0) == 0) continue;
        std::stringstream ss(line);
        std::string name, f, i, j, re, im;
        std::getline(ss, name, ',');
        std::getline(ss, f, ',');
        std::getline(ss, i, ',');
        std::getline(ss, j, ',');
        std::getline(ss, re, ',');
        std::getline(ss, im, ',');
        Tm& t = out[name];
        if (std::stoi(i) == 0 && std::stoi(j) == kCols[0]) t.freq.push_back(std::stod(f));  // rows: column, frequency, row
        t.col[std::stoi(j)].push_back({std::stod(re), std::stod(im)});
    }
    return out;
}

void writeReference(const std::string& path) {
    std::ofstream o(path);
    o << "# Whirl reference TMs of the identification-settings regression test (tests/test_tm_regression.cpp)\n"
         "# written by: build/tests/test_tm_regression --write-reference tests/data/tm_reference.csv\n"
         "# propeller models/propeller.yaml, V = 142 m/s, pitch_075 = 41 deg, rho = 1.255 kg/m^3, raised-cosine pulse\n"
         "# 5e-4 m / rad of width 1/30 s, 50 samples per width; integration: RK-Merson, accuracy 1e-6, step capped at\n"
         "# the output interval (the settings before free stepping); chain blades at accuracy 1e-8 (converged)\n"
         "# H[row i][column j] = hub load i / hub DOF j in the hub frame (conventions.hpp); rows Fx Fy Fz (N) Mx My Mz\n"
         "# (N m), columns y (m, j = 1) and theta (rad, j = 4)\n"
         "case,freq_hz,row,col,re,im\n";
    char buf[256];
    for (const Case& c : cases()) {
        const Tm t = identified(capped(c));
        for (int j : kCols)
            for (std::size_t k = 0; k < t.freq.size(); ++k)
                for (int i = 0; i < 6; ++i) {
                    const std::complex<double> h = t.col.at(j)[k * 6 + i];
                    std::snprintf(buf, sizeof buf, "%s,%.17g,%d,%d,%.17g,%.17g\n", c.name, t.freq[k], i, j, h.real(), h.imag());
                    o << buf;
                }
        std::printf("%s: %zu frequencies\n", c.name, t.freq.size());
    }
}

// largest |H - H_ref| over 0..30 Hz and the six rows, relative to the largest |H_ref| of the column
double columnDeviation(const Tm& a, const Tm& ref, int j) {
    double num = 0, den = 0;
    for (std::size_t k = 0; k < ref.freq.size() && ref.freq[k] <= 30.0 + 1e-9; ++k)
        for (int i = 0; i < 6; ++i) {
            num = std::max(num, std::abs(a.col.at(j)[k * 6 + i] - ref.col.at(j)[k * 6 + i]));
            den = std::max(den, std::abs(ref.col.at(j)[k * 6 + i]));
        }
    return num / den;
}

void compare(const Case& c, const Tm& t, const std::map<std::string, Tm>& ref, double tol) {
    ASSERT_TRUE(ref.count(c.name)) << "no reference for " << c.name;
    const Tm& r = ref.at(c.name);
    ASSERT_EQ(t.freq.size(), r.freq.size()) << c.name;
    for (std::size_t k = 0; k < r.freq.size(); ++k) ASSERT_NEAR(t.freq[k], r.freq[k], 1e-9 * (1 + r.freq[k])) << c.name;
    for (int j : kCols) {
        const double d = columnDeviation(t, r, j);
        std::printf("%s, column %s: deviation from the reference %.2e of the column maximum\n", c.name, kDofNames[j], d);
        EXPECT_LT(d, tol) << c.name << ", column " << kDofNames[j];
    }
}
}  // namespace

// The default settings (free steps at accuracy 1e-4, the steady loads for the reference run of modal blades)
// against the reference: within 1e-4 of each column's maximum.
TEST(TmRegression, DefaultSettingsReproduceTheReferenceTm) {
    const auto ref = readReference();
    for (const Case& c : cases()) compare(c, identified(c), ref, 1e-4);
}

// The capped steps at accuracy 1e-6 are the reference's own settings: the same TM to round-off (the 3-mode case;
// the others cost minutes with capped steps).
TEST(TmRegression, CappedStepsReproduceTheReference) {
    const auto ref = readReference();
    compare(capped(cases().front()), identified(capped(cases().front())), ref, 1e-12);
}

// The implicit BDF stepping (SUNDIALS CVODE, StepPolicy::Bdf) at the identification's default accuracy: the same
// TMs within 1e-4 of each column's maximum, for the modal cases (the chain case: the next test).
TEST(TmRegression, BdfStepsReproduceTheReferenceTm) {
    const auto ref = readReference();
    for (Case c : cases()) {
        if (c.set.sim.blades == sim::BladeModel::Chain) continue;
        c.set.sim.step = sim::StepPolicy::Bdf;
        compare(c, identified(c), ref, 1e-4);
    }
}

// Chain blades with BDF steps (their free joint angles and speeds integrated by CVODE, scaled as the modal states,
// at the identification's default accuracy, identify::identificationAccuracy): the chain12 reference TM within 1e-4
// of each column's maximum.
TEST(TmRegression, BdfStepsReproduceTheChainReferenceTm) {
    const auto ref = readReference();
    for (Case c : cases()) {
        if (c.set.sim.blades != sim::BladeModel::Chain) continue;
        c.set.sim.step = sim::StepPolicy::Bdf;
        compare(c, identified(c), ref, 1e-4);
    }
}

// The linear method (TmMethod::Linear: the Simbody model linearised about the steady state, its transfer function in
// the frequency domain, no pulse, no integration) against the pulse reference: an independent check of both, within
// 1e-3 of each column's maximum for every blade model (the pulse's own sampling and amplitude errors are ~2e-4 of it,
// tests/test_linear_tm.cpp; the chain's 12-width record adds its truncation).
TEST(TmRegression, LinearMethodReproducesThePulseTm) {
    const auto ref = readReference();
    for (Case c : cases()) {
        c.set.method = TmMethod::Linear;
        const PointTM p = identifyPoint(whirl::test::referencePropeller(), c.set, kV, kPitch);
        std::printf("%s: linear TM, %d states, periodic remainder %.2e, harmonic remainder %.2e, A variation %.2e\n", c.name,
                    p.linear_states, p.periodic_remainder, p.harmonic_remainder, p.a_variation);
        // the multiblade checks of the linearisation: time-invariant hub loads, coefficients within 2/rev, constant A
        EXPECT_LT(p.periodic_remainder, 1e-5) << c.name;
        EXPECT_LT(p.harmonic_remainder, 1e-4) << c.name;
        EXPECT_LT(p.a_variation, 1e-9) << c.name;
        Tm t;
        t.freq = p.freq;
        for (int j : kCols)
            for (std::size_t k = 0; k < p.freq.size(); ++k)
                for (int i = 0; i < 6; ++i) t.col[j].push_back(p.at(k, i, j));
        compare(c, t, ref, 1e-3);
    }
}

int main(int argc, char** argv) {
    for (int a = 1; a + 1 < argc; ++a)
        if (std::strcmp(argv[a], "--write-reference") == 0) {
            writeReference(argv[a + 1]);
            return 0;
        }
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
