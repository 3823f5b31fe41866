// TM file checksum and attribute ranges (issue 10 §2, third bullet): the `checksum` attribute covers V, freq,
// H, rho, Omega, mass_removed, frame, units and rotation (not only H), so a file whose rho, mass_removed or
// rotation attribute was changed after writing is rejected; attributes out of range (rho <= 0, k_scale <= 0,
// ...) are rejected on writing and reading; a format-1 file without `checksum` (written before it existed)
// is still read, with checksum_scope "H". Format 2 (the current one) must carry checksum and trim_checksum: a
// file whose protection was deleted is rejected (review: a TM with the mass left in and a forged density passed
// as "H only" with exit 0), and its checksum also covers dof_order, load_order and load_sign.
#include "whirl/error.hpp"
#include "whirl/hdf5_io.hpp"
#include "whirl/tm/file.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

using namespace whirl;
namespace fs = std::filesystem;

namespace {
std::string path(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("whirl_tm_checksum_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return (d / name).string();
}
whirl::tm::TransferMatrixSet sample() {
    whirl::tm::TransferMatrixSet t;
    t.resize(2, 2);
    t.V = {50.0, 100.0};
    t.freq = {0.0, 10.0};
    for (std::size_t k = 0; k < t.H.size(); ++k) t.H[k] = {0.5 * k, -1.0 * k};
    t.omega = 168.3;
    t.rho = 1.255;
    t.mass_removed = true;
    return t;
}
// Overwrites (deletes and re-creates) a root attribute with the HDF5 C API, as another tool would.
void setNumber(const std::string& file, const char* name, double v) {
    hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Adelete(f, name), 0);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(f, name, H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), 0);
    H5Aclose(a);
    H5Sclose(s);
    H5Fclose(f);
}
void setText(const std::string& file, const char* name, const std::string& v) {
    hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Adelete(f, name), 0);
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, v.size() + 1);
    H5Tset_strpad(type, H5T_STR_NULLTERM);
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(f, name, type, s, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(H5Awrite(a, type, v.c_str()), 0);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(type);
    H5Fclose(f);
}
void deleteAttr(const std::string& file, const char* name) {
    hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Adelete(f, name), 0);
    H5Fclose(f);
}
void expectRejected(const std::string& file, const std::string& needle) {
    try {
        whirl::tm::readTmFile(file);
        ADD_FAILURE() << "no exception for " << file;
    } catch (const Error& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find(file), std::string::npos) << w;
        EXPECT_NE(w.find(needle), std::string::npos) << w;
    }
}
}  // namespace

TEST(TmChecksum, ChangedAttributesAreDetected) {
    const std::string p = path("base.h5");
    whirl::tm::writeTmFile(p, sample());
    EXPECT_EQ(whirl::tm::readTmFile(p).checksum_scope, "all");
    const std::string a = path("rho.h5"), b = path("mass.h5"), c = path("rotation.h5"), d = path("omega.h5");
    for (const auto& q : {a, b, c, d}) fs::copy_file(p, q, fs::copy_options::overwrite_existing);
    setNumber(a, "rho_kg_m3", 1.225);
    setNumber(b, "mass_removed", 0.0);
    setText(c, "rotation", "plus_x");
    setNumber(d, "omega_rad_s", 150.0);
    for (const auto& q : {a, b, c, d}) expectRejected(q, "checksum does not match the data and attributes it covers");
    // H_checksum alone would not have seen them: it still matches
    EXPECT_EQ(whirl::tm::hChecksum(sample().H), whirl::tm::hChecksum(sample().H));
}

// a format-1 file as Whirl wrote it before the `checksum` attribute (H_checksum only)
void makeFormat1WithoutChecksum(const std::string& p) {
    setNumber(p, "format_version", 1.0);
    deleteAttr(p, "checksum");
    deleteAttr(p, "trim_checksum");
}

TEST(TmChecksum, OlderFilesWithoutTheChecksumAreReadWithHOnly) {
    const std::string p = path("old.h5");
    whirl::tm::writeTmFile(p, sample());
    makeFormat1WithoutChecksum(p);
    const whirl::tm::TransferMatrixSet t = whirl::tm::readTmFile(p);
    EXPECT_EQ(t.checksum_scope, "H");
    EXPECT_EQ(t.rho, 1.255);
    // a format-1 file with the format-1 checksum (without the orders and the sign) is verified as before
    const std::string q = path("old_full.h5");
    whirl::tm::writeTmFile(q, sample());
    setNumber(q, "format_version", 1.0);
    setText(q, "checksum", whirl::tm::dataChecksum(sample(), 1));
    EXPECT_EQ(whirl::tm::readTmFile(q).checksum_scope, "all");
    setNumber(q, "rho_kg_m3", 1.225);
    expectRejected(q, "checksum does not match the data and attributes it covers");
}

// Review: deleting the `checksum` attribute of a current file fell back to "H only" with exit 0, so a TM with the
// propeller mass left in (mass_removed = 0 changed to 1) and a forged density passed. A format-2 file without
// checksum or trim_checksum is rejected; load_sign (what H means) is covered.
TEST(TmChecksum, Format2FilesMustCarryTheirWholeProtection) {
    whirl::tm::TransferMatrixSet withMass = sample();
    withMass.mass_removed = false;
    const std::string p = path("forged.h5");
    whirl::tm::writeTmFile(p, withMass);
    ASSERT_EQ(whirl::tm::readTmFile(p).checksum_scope, "all");
    deleteAttr(p, "checksum");
    setNumber(p, "mass_removed", 1.0);
    setNumber(p, "rho_kg_m3", 1.5 * 1.255);
    expectRejected(p, "attribute 'checksum' is missing: a format-2 file carries it");
    const std::string q = path("no_trim_checksum.h5");
    whirl::tm::writeTmFile(q, sample());
    deleteAttr(q, "trim_checksum");
    expectRejected(q, "attribute 'trim_checksum' is missing");
    const std::string r = path("load_sign.h5");
    whirl::tm::writeTmFile(r, sample());
    setText(r, "load_sign", "loads on the propeller by the hub");
    expectRejected(r, "checksum does not match the data and attributes it covers");
}

TEST(TmChecksum, AttributesAreRangeChecked) {
    for (auto [name, value] : std::vector<std::pair<const char*, double>>{
             {"rho_kg_m3", NAN}, {"rho_kg_m3", -1.0}, {"k_scale", 0.0}, {"m_scale", -2.0}, {"omega_rad_s", 0.0}, {"f_max_hz", -1.0}}) {
        const std::string p = path(std::string("range_") + name + ".h5");
        whirl::tm::writeTmFile(p, sample());
        makeFormat1WithoutChecksum(p);  // an older file: only the range check can catch it
        setNumber(p, name, value);
        expectRejected(p, std::string("attribute ") + name + " must be finite and");
    }
    const std::string p = path("mass_flag.h5");
    whirl::tm::writeTmFile(p, sample());
    setNumber(p, "mass_removed", 0.5);
    expectRejected(p, "attribute mass_removed must be 0 or 1");
    const std::string u = path("units.h5");
    whirl::tm::writeTmFile(u, sample());
    makeFormat1WithoutChecksum(u);
    setText(u, "units", "kg-m-s");
    expectRejected(u, "attribute units must be SI or t-mm-s");
    // and on writing (rho = 0 is a vacuum TM: valid, tests/test_identify.cpp)
    whirl::tm::TransferMatrixSet t = sample();
    t.rho = -1.0;
    EXPECT_THROW(whirl::tm::writeTmFile(path("w.h5"), t), Error);
    t = sample();
    t.k_scale = -1.0;
    EXPECT_THROW(whirl::tm::writeTmFile(path("w.h5"), t), Error);
}

// String attributes as other tools write them: numpy/h5py fixed-length strings are null-padded without a
// terminator (NULLPAD, size = length), h5py's Python str is variable-length. Both must read back whole (the
// last character was lost before). The attribute `trim_law` is not covered by the checksum, so the file stays valid.
TEST(TmChecksum, StringAttributesOfOtherToolsReadWhole) {
    const std::string f = path("strpad.h5");
    whirl::tm::TransferMatrixSet t = sample();
    t.trim_law = "placeholder";
    whirl::tm::writeTmFile(f, t);
    const std::string v = "windmill";
    {
        hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(h, 0);
        ASSERT_GE(H5Adelete(h, "trim_law"), 0);
        hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, v.size());  // no room for a terminator
        H5Tset_strpad(type, H5T_STR_NULLPAD);
        hid_t s = H5Screate(H5S_SCALAR);
        hid_t a = H5Acreate2(h, "trim_law", type, s, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(H5Awrite(a, type, v.data()), 0);
        H5Aclose(a);
        H5Sclose(s);
        H5Tclose(type);
        H5Fclose(h);
    }
    EXPECT_EQ(whirl::tm::readTmFile(f).trim_law, v);
    {
        hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(h, 0);
        ASSERT_GE(H5Adelete(h, "trim_law"), 0);
        hid_t type = H5Tcopy(H5T_C_S1);
        H5Tset_size(type, H5T_VARIABLE);
        hid_t s = H5Screate(H5S_SCALAR);
        hid_t a = H5Acreate2(h, "trim_law", type, s, H5P_DEFAULT, H5P_DEFAULT);
        const char* p = v.c_str();
        ASSERT_GE(H5Awrite(a, type, &p), 0);
        H5Aclose(a);
        H5Sclose(s);
        H5Tclose(type);
        H5Fclose(h);
    }
    EXPECT_EQ(whirl::tm::readTmFile(f).trim_law, v);
}

// A FIFO given as a TM file is refused at once (it used to block in the HDF5 open).
TEST(TmChecksum, FifoIsRefused) {
    const std::string f = path("fifo.h5");
    fs::remove(f);
    ASSERT_EQ(::mkfifo(f.c_str(), 0600), 0);
    expectRejected(f, "not a regular file");
}

// An embedded model text over HDF5's 64 KiB compact-attribute limit (a 200 KB propeller file) is written and
// read back whole (writing it used to fail after the computation).
TEST(TmChecksum, LongModelTextRoundTrips) {
    const std::string f = path("longtext.h5");
    whirl::tm::TransferMatrixSet t = sample();
    while (t.model_text.size() < 200000) t.model_text += "# a long propeller file: comment line to pass the 64 KiB limit\n";
    whirl::tm::writeTmFile(f, t);
    EXPECT_EQ(whirl::tm::readTmFile(f).model_text, t.model_text);
}

// A dataset whose header declares far more numbers than the file holds (found by fuzz_tm_file: a small file made
// HDF5 allocate over 2 GB of fill values) is an error before anything is allocated, in the TM reader and in the
// generic dataset reader; a real file of the same shape still reads.
TEST(TmChecksum, DatasetDeclaringMoreThanTheFileHoldsIsAnError) {
    const std::string f = path("huge_decl.h5");
    whirl::tm::writeTmFile(f, sample());
    {
        hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(h, 0);
        ASSERT_GE(H5Ldelete(h, "H_re", H5P_DEFAULT), 0);
        const hsize_t dims[4] = {2, 2, 6, 6}, big[1] = {50000000};
        hid_t sp = H5Screate_simple(4, dims, nullptr);
        hid_t d = H5Dcreate2(h, "H_re", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);  // never written
        H5Dclose(d);
        H5Sclose(sp);
        sp = H5Screate_simple(1, big, nullptr);
        d = H5Dcreate2(h, "huge", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Dclose(d);
        H5Sclose(sp);
        H5Fclose(h);
    }
    try {
        whirl::tm::readTmFile(f);
        ADD_FAILURE() << "an unwritten dataset was read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("dataset 'H_re' declares 144 numbers"), std::string::npos) << e.what();
    }
    EXPECT_LT(fs::file_size(f), 100000u);
    try {
        h5::readDataset(f, "huge");
        ADD_FAILURE() << "5e7 numbers read from a small file";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("declares 50000000 numbers"), std::string::npos) << e.what();
    }
    const std::string g = path("normal.h5");
    whirl::tm::writeTmFile(g, sample());
    EXPECT_NO_THROW(whirl::tm::readTmFile(g));
}

// The trim datasets (the steady-load term of the flutter equation uses trim/torque) are protected by
// `trim_checksum`: a torque changed after writing is detected; a format-1 file without the attribute (written
// before it) is read with trim_checksum_verified = false.
TEST(TmChecksum, TrimTorqueIsProtected) {
    whirl::tm::TransferMatrixSet t = sample();
    t.trim_pitch_075 = {0.6, 0.7};
    t.trim_thrust = {400.0, -200.0};
    t.trim_torque = {2900.0, 3100.0};
    t.trim_power = {2900.0 * 168.3, 3100.0 * 168.3};
    t.trim_converged = {1.0, 1.0};
    const std::string f = path("trim.h5");
    whirl::tm::writeTmFile(f, t);
    EXPECT_TRUE(whirl::tm::readTmFile(f).trim_checksum_verified);
    {
        hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        ASSERT_GE(h, 0);
        hid_t d = H5Dopen2(h, "trim/torque", H5P_DEFAULT);
        ASSERT_GE(d, 0);
        const double altered[2] = {2900.0, 6200.0};
        ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, altered), 0);
        H5Dclose(d);
        H5Fclose(h);
    }
    expectRejected(f, "trim_checksum does not match");
    const std::string g = path("trim_old.h5");
    whirl::tm::writeTmFile(g, t);
    setNumber(g, "format_version", 1.0);
    deleteAttr(g, "trim_checksum");
    setText(g, "checksum", whirl::tm::dataChecksum(t, 1));
    const whirl::tm::TransferMatrixSet old = whirl::tm::readTmFile(g);
    EXPECT_FALSE(old.trim_checksum_verified);
    EXPECT_EQ(old.trim_torque, t.trim_torque);
}
