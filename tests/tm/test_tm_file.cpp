// TM files (whirl/tm/file.hpp): the layout of issue 4 / SPEC §10 round-trips exactly, and a file Whirl
// did not write, a truncated one or an altered one is rejected with a message naming the file.
// Reference: issue 4 "TM file (HDF5)" (datasets V, freq, H_re, H_im [nV][nf][6][6], attributes).
#include "whirl/checksum.hpp"
#include "whirl/error.hpp"
#include "whirl/hdf5_io.hpp"
#include "whirl/io.hpp"
#include "whirl/tm/file.hpp"
#include "whirl/hdf5_layer.hpp"  // common/src: the child-process check of HDF5 reads

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

using namespace whirl;
namespace fs = std::filesystem;

namespace {
constexpr double kMarker = 1234.5678125;  // a value whose bytes are found in the file (altered-data test)

whirl::tm::TransferMatrixSet sample() {
    whirl::tm::TransferMatrixSet t;
    t.resize(3, 5);
    t.V = {28.4, 85.2, 142.0};
    t.freq = {0.0, 0.6, 1.2, 15.0, 30.0};
    for (std::size_t iv = 0; iv < 3; ++iv)
        for (std::size_t jf = 0; jf < 5; ++jf)
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j)
                    t.at(iv, jf, i, j) = {std::sin(1.0 + iv + 0.1 * jf + i - 2.0 * j), 1e3 * std::cos(0.3 * jf * (i + 1) + j)};
    t.at(1, 2, 4, 5) = {kMarker, -2.0};
    t.trim_pitch_075 = {0.5, 0.7, 0.8};
    t.trim_thrust = {100.0, -50.0, -300.0};
    t.trim_torque = {0.0, 0.0, 0.0};
    t.trim_power = {0.0, 0.0, 0.0};
    t.trim_converged = {1, 1, 1};
    t.trim_blade_max_real = {-1.5, NAN, 2.25};
    t.trim_blade_freq = {110.0, NAN, 126.5};
    t.quality_linearity = {1e-4, NAN, 2e-4};
    t.rotation = "plus_x";
    t.omega = 168.3;
    t.rho = 1.255;
    t.blade_variant = "modal";
    t.k_scale = 0.5;
    t.m_scale = 1.25;
    t.n_modes = 3;
    t.trim_law = "windmill";
    t.pulse_amplitude = 5e-4;
    t.pulse_width = 1.0 / 30.0;
    t.pulse_samples_per_width = 402;
    t.pulse_record_widths = 50;
    t.f_max = 30;
    t.mass_removed = true;
    t.gyroscopic_included = false;
    t.mask = "mask3";
    t.operations = {"mass elimination (Eq. 4.2-4.3) with diag(7.71, 7.71, 7.71, 3.597, 1.806, 1.806)", "mask3"};
    t.model_file = "models/propeller.yaml";
    t.model_text = "kind: propeller\nname: x\n";
    return t;
}

std::string tmpPath(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("whirl_tm_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return (d / name).string();
}

template <class F>
void expectRejected(F f, const std::string& path, const std::string& needle) {
    try {
        f();
        ADD_FAILURE() << "no exception; expected one mentioning '" << needle << "'";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(path), std::string::npos) << "message does not name the file: " << m;
        EXPECT_NE(m.find(needle), std::string::npos) << "message: " << m;
    }
}
}  // namespace

TEST(TmFile, RoundTripIsExact) {
    const std::string p = tmpPath("roundtrip.h5");
    const whirl::tm::TransferMatrixSet a = sample();
    whirl::tm::writeTmFile(p, a);
    EXPECT_FALSE(fs::exists(p + ".tmp." + std::to_string(::getpid())));  // atomic: no temp file left
    const whirl::tm::TransferMatrixSet b = whirl::tm::readTmFile(p);
    EXPECT_EQ(b.V, a.V);
    EXPECT_EQ(b.freq, a.freq);
    ASSERT_EQ(b.H.size(), a.H.size());
    for (std::size_t k = 0; k < a.H.size(); ++k) ASSERT_EQ(b.H[k], a.H[k]) << k;  // bit-identical
    EXPECT_EQ(b.at(1, 2, 4, 5), std::complex<double>(kMarker, -2.0));
    EXPECT_EQ(b.trim_pitch_075, a.trim_pitch_075);
    EXPECT_EQ(b.trim_thrust, a.trim_thrust);
    EXPECT_EQ(b.trim_converged, a.trim_converged);
    ASSERT_EQ(b.trim_blade_max_real.size(), 3u);
    EXPECT_EQ(b.trim_blade_max_real[2], 2.25);
    EXPECT_TRUE(std::isnan(b.trim_blade_max_real[1]));
    ASSERT_EQ(b.trim_blade_freq.size(), 3u);
    EXPECT_EQ(b.trim_blade_freq[0], 110.0);
    ASSERT_EQ(b.quality_linearity.size(), 3u);
    EXPECT_TRUE(std::isnan(b.quality_linearity[1]));
    EXPECT_TRUE(b.quality_mirror_error.empty());
    EXPECT_EQ(b.frame, "P");
    EXPECT_EQ(b.units, "SI");
    EXPECT_EQ(b.dof_order, "x,y,z,phi,theta,psi");
    EXPECT_EQ(b.load_order, "Fx,Fy,Fz,Mx,My,Mz");
    EXPECT_EQ(b.rotation, "plus_x");
    EXPECT_EQ(b.omega, 168.3);
    EXPECT_EQ(b.rho, 1.255);
    EXPECT_EQ(b.blade_variant, "modal");
    EXPECT_EQ(b.k_scale, 0.5);
    EXPECT_EQ(b.m_scale, 1.25);
    EXPECT_EQ(b.n_modes, 3);
    EXPECT_EQ(b.trim_law, "windmill");
    EXPECT_EQ(b.pulse_shape, "raised_cosine");
    EXPECT_EQ(b.pulse_amplitude, 5e-4);
    EXPECT_EQ(b.pulse_samples_per_width, 402);
    EXPECT_EQ(b.f_max, 30);
    EXPECT_TRUE(b.mass_removed);
    EXPECT_FALSE(b.gyroscopic_included);
    EXPECT_EQ(b.mask, "mask3");
    EXPECT_EQ(b.operations, a.operations);
    EXPECT_EQ(b.model_text, a.model_text);
    EXPECT_EQ(b.model_hash, hashText(a.model_text));
    EXPECT_EQ(b.whirl_version, whirl::version());
}

TEST(TmFile, RejectsAFileThatIsNotHdf5) {
    const std::string p = tmpPath("text.h5");
    std::ofstream(p) << "V, freq\n1, 2\n";
    expectRejected([&] { whirl::tm::readTmFile(p); }, p, "not an HDF5 file");
    expectRejected([&] { whirl::tm::readTmFile(p + ".missing"); }, p + ".missing", "cannot open");
}

TEST(TmFile, RejectsATruncatedFile) {
    const std::string p = tmpPath("full.h5"), q = tmpPath("truncated.h5");
    whirl::tm::writeTmFile(p, sample());
    std::ifstream in(p, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 4000u);
    for (std::size_t keep : {bytes.size() / 2, bytes.size() - 64, std::size_t(600)}) {
        std::ofstream(q, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(keep));
        expectRejected([&] { whirl::tm::readTmFile(q); }, q, "not a valid Whirl TM file");
    }
}

TEST(TmFile, RejectsAnHdf5FileWhirlDidNotWrite) {
    const std::string p = tmpPath("foreign.h5");
    // right dataset names and shapes, but no Whirl format attribute
    h5::writeFile(p, {{"V", {1}, {10.0}}, {"freq", {1}, {1.0}}}, {{"frame", "P"}});
    expectRejected([&] { whirl::tm::readTmFile(p); }, p, "was not written by Whirl");
}

TEST(TmFile, RejectsAlteredData) {
    const std::string p = tmpPath("altered.h5");
    whirl::tm::writeTmFile(p, sample());
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    char pat[sizeof(double)];
    std::memcpy(pat, &kMarker, sizeof pat);
    const auto pos = bytes.find(std::string(pat, sizeof pat));
    ASSERT_NE(pos, std::string::npos);
    const double other = kMarker + 1.0;
    f.seekp(static_cast<std::streamoff>(pos));
    f.write(reinterpret_cast<const char*>(&other), sizeof other);
    f.close();
    expectRejected([&] { whirl::tm::readTmFile(p); }, p, "H_checksum does not match");
}

TEST(TmFile, WriterValidatesAndLeavesNothingBehind) {
    whirl::tm::TransferMatrixSet t = sample();
    t.V = {28.4, 20.0, 142.0};
    const std::string p = tmpPath("bad.h5");
    expectRejected([&] { whirl::tm::writeTmFile(p, t); }, p, "V must increase strictly");
    EXPECT_FALSE(fs::exists(p));
    t = sample();
    t.H.pop_back();
    expectRejected([&] { whirl::tm::writeTmFile(p, t); }, p, "H has");
    const std::string nodir = tmpPath("no/such/dir/x.h5");
    expectRejected([&] { whirl::tm::writeTmFile(nodir, sample()); }, nodir, "cannot create");
    EXPECT_FALSE(fs::exists(nodir));
}

// Damaged files cannot take the reading process down (issue 16): libhdf5 reads every file in a child process
// (whirl/hdf5_layer.hpp) and the result comes back packed. A crash there (here a SIGSEGV raised by the read,
// as libhdf5 overflows a buffer in H5Aexists on a corrupted attribute message) is a whirl::Error naming the file;
// the read's own errors come back with their message, its result byte for byte; nothing it does to its memory
// reaches this process.
TEST(TmFile, ACrashWhileReadingEndsOnlyTheReadingProcess) {
    EXPECT_EQ(detail::readInChild([] { return std::string("packed\0result", 13); }, "ok.h5"), std::string("packed\0result", 13));
    expectRejected([] { detail::readInChild([]() -> std::string { std::raise(SIGSEGV); return {}; }, "damaged.h5"); }, "damaged.h5",
                   "a damaged file: reading it crashed the HDF5 library (Segmentation fault)");
    expectRejected([] { detail::readInChild([]() -> std::string { std::abort(); }, "damaged.h5"); }, "damaged.h5", "(Aborted)");
    expectRejected([] { detail::readInChild([]() -> std::string { throw Error("bad.h5: dataset 'V' is missing"); }, "bad.h5"); },
                   "bad.h5", "dataset 'V' is missing");
    int touched = 0;
    detail::readInChild([&] { touched = 1; return std::string(); }, "ok.h5");
    EXPECT_EQ(touched, 0);
    // a large result (a dataset of 1e6 numbers) comes through the pipe whole
    const h5::Dataset big{"big", {1000, 1000}, std::vector<double>(1000000, 0.25)};
    const std::string f = tmpPath("big.h5");
    h5::writeFile(f, {big}, {});
    const h5::Dataset back = h5::readDataset(f, "big");
    EXPECT_EQ(back.dims, big.dims);
    EXPECT_EQ(back.data, big.data);
}

// The inputs that crashed libhdf5 in fuzz_tm_file's mutation runs (tests/fuzz/corpus/fuzz_tm_file/crash-*) are
// rejected as damaged files; every stored input of the corpus gives a whirl::Error or a valid set, never a crash.
TEST(TmFile, StoredFuzzInputsAreRejectedWithoutACrash) {
    const fs::path corpus = fs::path(WHIRL_SOURCE_DIR) / "tests/fuzz/corpus/fuzz_tm_file";
    int crashers = 0;
    for (const auto& e : fs::directory_iterator(corpus)) {
        const std::string f = e.path().string();
        const bool crasher = e.path().filename().string().rfind("crash-", 0) == 0;
        crashers += crasher ? 1 : 0;
        try {
            (void)whirl::tm::readTmFile(f);
            EXPECT_FALSE(crasher) << f << " reads as a TM file";
        } catch (const Error& err) {
            EXPECT_EQ(std::string(err.what()).rfind(f + ": ", 0), 0u) << err.what();
        }
        for (const char* ds : {"V", "freq", "trim/thrust"}) {
            try {
                (void)h5::readDataset(f, ds);
            } catch (const Error&) {
            }
        }
    }
    EXPECT_GT(crashers, 0) << "no stored crash input in " << corpus;
}

TEST(TmFile, IsTmFileKnowsWhirlsTmFiles) {
    const std::string p = tmpPath("is_tm.h5"), other = tmpPath("other.h5"), text = tmpPath("text.h5");
    whirl::tm::writeTmFile(p, sample());
    h5::writeFile(other, {{"V", {1}, {1.0}}}, {{"format", "something-else"}});
    std::ofstream(text) << "not HDF5\n";
    EXPECT_TRUE(whirl::tm::isTmFile(p));
    EXPECT_FALSE(whirl::tm::isTmFile(other));
    EXPECT_FALSE(whirl::tm::isTmFile(text));
    EXPECT_FALSE(whirl::tm::isTmFile(tmpPath("missing.h5")));
}
