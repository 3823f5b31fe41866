// TM files in HDF5 (see tm_file.hpp for the layout). HDF5 C API only (libhdf5-dev).
#include "whirl/tm_file.hpp"

#include <algorithm>
#include <filesystem>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/hdf5_io.hpp"
#include "whirl/io.hpp"
#include "hdf5_lock.hpp"

namespace whirl::tm {

void TransferMatrixSet::resize(std::size_t nv, std::size_t nfreq) {
    V.assign(nv, 0.0);
    freq.assign(nfreq, 0.0);
    H.assign(nv * nfreq * 36, std::complex<double>(0.0, 0.0));
}

void TransferMatrixSet::validate(const std::string& who) const {
    if (V.empty()) throw Error(fmt::format("{}: the speed list V is empty", who));
    if (freq.empty()) throw Error(fmt::format("{}: the frequency list freq is empty", who));
    for (std::size_t i = 0; i < V.size(); ++i) {
        if (!std::isfinite(V[i]) || V[i] < 0.0) throw Error(fmt::format("{}: V[{}] must be finite and >= 0 m/s (got {})", who, i, V[i]));
        if (i > 0 && !(V[i] > V[i - 1])) throw Error(fmt::format("{}: V must increase strictly (V[{}] = {} after {})", who, i, V[i], V[i - 1]));
    }
    for (std::size_t j = 0; j < freq.size(); ++j) {
        if (!std::isfinite(freq[j]) || freq[j] < 0.0)
            throw Error(fmt::format("{}: freq[{}] must be finite and >= 0 Hz (got {})", who, j, freq[j]));
        if (j > 0 && !(freq[j] > freq[j - 1]))
            throw Error(fmt::format("{}: freq must increase strictly (freq[{}] = {} after {})", who, j, freq[j], freq[j - 1]));
    }
    if (H.size() != V.size() * freq.size() * 36)
        throw Error(fmt::format("{}: H has {} entries, expected nV x nf x 6 x 6 = {}", who, H.size(), V.size() * freq.size() * 36));
    for (std::size_t k = 0; k < H.size(); ++k)
        if (!std::isfinite(H[k].real()) || !std::isfinite(H[k].imag())) {
            const std::size_t iv = k / (freq.size() * 36), jf = (k / 36) % freq.size();
            throw Error(fmt::format("{}: H at V[{}], freq[{}], entry ({}, {}) is not finite", who, iv, jf, (k / 6) % 6, k % 6));
        }
    auto perV = [&](const std::vector<double>& v, const char* name) {
        if (!v.empty() && v.size() != V.size())
            throw Error(fmt::format("{}: {} has {} values, expected one per speed ({})", who, name, v.size(), V.size()));
    };
    perV(trim_pitch_075, "trim/pitch_075");
    perV(trim_thrust, "trim/thrust");
    perV(trim_torque, "trim/torque");
    perV(trim_power, "trim/power");
    perV(trim_converged, "trim/converged");
    perV(trim_blade_max_real, "trim/blade_max_real");
    perV(trim_blade_freq, "trim/blade_freq");
    perV(quality_linearity, "quality/linearity");
    perV(quality_end_residual, "quality/end_residual");
    perV(quality_mirror_error, "quality/mirror_error");
    perV(quality_low_frequency_error, "quality/low_frequency_error");
    perV(quality_periodic_remainder, "quality/periodic_remainder");
    perV(quality_linear_deviation, "quality/linear_deviation");
    if (rotation != "minus_x" && rotation != "plus_x")
        throw Error(fmt::format("{}: rotation must be minus_x or plus_x (got '{}')", who, rotation));
    if (dof_order != "x,y,z,phi,theta,psi")
        throw Error(fmt::format("{}: DOF order must be x,y,z,phi,theta,psi (got '{}')", who, dof_order));
    if (load_order != "Fx,Fy,Fz,Mx,My,Mz")
        throw Error(fmt::format("{}: load order must be Fx,Fy,Fz,Mx,My,Mz (got '{}')", who, load_order));
}

void TransferMatrixSet::validateAttributes(const std::string& who) const {
    auto positive = [&](double v, const char* name, const char* unit) {
        if (!std::isfinite(v) || !(v > 0.0)) throw Error(fmt::format("{}: attribute {} must be finite and > 0{} (got {})", who, name, unit, v));
    };
    auto nonNegative = [&](double v, const char* name, const char* unit) {
        if (!std::isfinite(v) || v < 0.0) throw Error(fmt::format("{}: attribute {} must be finite and >= 0{} (got {})", who, name, unit, v));
    };
    nonNegative(rho, "rho_kg_m3", " kg/m^3");  // 0: a vacuum identification (the mass and inertia terms alone)
    positive(omega, "omega_rad_s", " rad/s");
    positive(k_scale, "k_scale", "");
    positive(m_scale, "m_scale", "");
    if (n_modes < 0) throw Error(fmt::format("{}: attribute n_modes must be >= 0 (got {})", who, n_modes));
    nonNegative(f_max, "f_max_hz", " Hz");
    nonNegative(pulse_amplitude, "pulse_amplitude", "");
    nonNegative(pulse_width, "pulse_width_s", " s");
    nonNegative(pulse_samples_per_width, "pulse_samples_per_width", "");
    nonNegative(pulse_record_widths, "pulse_record_widths", "");
    if (units != "SI" && units != "t-mm-s") throw Error(fmt::format("{}: attribute units must be SI or t-mm-s (got '{}')", who, units));
    if (mask != "none" && mask != "mask1" && mask != "mask2" && mask != "mask3")
        throw Error(fmt::format("{}: attribute mask must be none, mask1, mask2 or mask3 (got '{}')", who, mask));
    if (blade_variant != "rigid" && blade_variant != "modal" && blade_variant != "chain")
        throw Error(fmt::format("{}: attribute blade_variant must be rigid, modal or chain (got '{}')", who, blade_variant));
    if (frame.empty()) throw Error(fmt::format("{}: attribute frame must not be empty", who));
}

namespace {

// The bytes a checksum covers, hashed with the one FNV-1a helper of Whirl (hashText, io.hpp): doubles as
// stored (native = little-endian on every Debian target), a text with its length first.
class ChecksumBytes {
public:
    void num(double v) { bytes_.append(reinterpret_cast<const char*>(&v), sizeof v); }
    void text(const std::string& s) {
        num(static_cast<double>(s.size()));
        bytes_ += s;
    }
    std::string hex() const { return hashText(bytes_); }

private:
    std::string bytes_;
};

std::string checksum(const std::vector<std::complex<double>>& H) {
    // the bytes of H_re then H_im as stored
    ChecksumBytes f;
    for (const auto& z : H) f.num(z.real());
    for (const auto& z : H) f.num(z.imag());
    return f.hex();
}

// over the trim datasets (each with its length, so an empty one is distinct)
std::string trimChecksum(const TransferMatrixSet& t) {
    ChecksumBytes f;
    for (const std::vector<double>* v : {&t.trim_pitch_075, &t.trim_thrust, &t.trim_torque, &t.trim_power, &t.trim_converged}) {
        f.num(static_cast<double>(v->size()));
        for (double x : *v) f.num(x);
    }
    return f.hex();
}

using detail::Hid;
using detail::QuietHdf5;

// ---- writing ----
class Writer {
public:
    Writer(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}
    void str(const char* name, const std::string& v) {
        Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(type, v.size() + 1);
        H5Tset_strpad(type, H5T_STR_NULLTERM);
        Hid space(H5Screate(H5S_SCALAR), H5Sclose);
        Hid a(H5Acreate2(file_, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        check(a.ok() && H5Awrite(a, type, v.c_str()) >= 0, name);
    }
    void num(const char* name, double v) {
        Hid space(H5Screate(H5S_SCALAR), H5Sclose);
        Hid a(H5Acreate2(file_, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        check(a.ok() && H5Awrite(a, H5T_NATIVE_DOUBLE, &v) >= 0, name);
    }
    void dataset(hid_t loc, const char* name, const std::vector<hsize_t>& dims, const double* data) {
        Hid space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
        Hid dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        H5Pset_obj_track_times(dcpl, 0);  // no creation times: same data, byte-identical files
        Hid d(H5Dcreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
        check(d.ok() && H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0, name);
    }
    void check(bool ok, const char* what) const {
        if (!ok) throw Error(fmt::format("{}: cannot write '{}' to the HDF5 file", path_, what));
    }

private:
    hid_t file_;
    std::string path_;
};

// ---- reading ----
class Reader {
public:
    Reader(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}
    bool hasAttr(const char* name) const { return H5Aexists(file_, name) > 0; }
    std::string str(const char* name) const {
        if (!hasAttr(name)) fail(fmt::format("attribute '{}' is missing", name));
        Hid a(H5Aopen(file_, name, H5P_DEFAULT), H5Aclose);
        Hid type(H5Aget_type(a), H5Tclose);
        if (!a.ok() || !type.ok() || H5Tget_class(type) != H5T_STRING) fail(fmt::format("attribute '{}' must be a string", name));
        if (H5Tis_variable_str(type) > 0) {  // as h5py writes a Python str
            Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
            H5Tset_size(mem, H5T_VARIABLE);
            char* p = nullptr;
            if (H5Aread(a, mem, &p) < 0 || !p) fail(fmt::format("attribute '{}' cannot be read", name));
            std::string v(p);
            H5free_memory(p);
            return v;
        }
        // fixed length: read the bytes with the file's own size AND padding (a null-terminated memory type of the
        // same size drops the last character of a null-padded string, as numpy/h5py write them), then strip it
        const std::size_t n = H5Tget_size(type);
        const H5T_str_t pad = H5Tget_strpad(type);
        std::string buf(n, '\0');
        Hid mem(H5Tcopy(type), H5Tclose);
        if (H5Aread(a, mem, buf.data()) < 0) fail(fmt::format("attribute '{}' cannot be read", name));
        if (pad == H5T_STR_SPACEPAD) {
            while (!buf.empty() && buf.back() == ' ') buf.pop_back();
        } else {
            const auto z = buf.find('\0');
            if (z != std::string::npos) buf.resize(z);
        }
        return buf;
    }
    double num(const char* name) const {
        if (!hasAttr(name)) fail(fmt::format("attribute '{}' is missing", name));
        Hid a(H5Aopen(file_, name, H5P_DEFAULT), H5Aclose);
        Hid space(H5Aget_space(a), H5Sclose);
        Hid type(H5Aget_type(a), H5Tclose);
        if (!a.ok() || H5Sget_simple_extent_npoints(space) != 1 || H5Tget_class(type) != H5T_FLOAT)
            fail(fmt::format("attribute '{}' must be one number", name));
        double v = 0;
        if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) fail(fmt::format("attribute '{}' cannot be read", name));
        return v;
    }
    bool hasDataset(hid_t loc, const char* name) const { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }
    std::vector<double> dataset(hid_t loc, const char* name, const std::vector<hsize_t>& expect) const {
        if (!hasDataset(loc, name)) fail(fmt::format("dataset '{}' is missing", name));
        Hid d(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
        if (!d.ok()) fail(fmt::format("dataset '{}' cannot be opened", name));
        Hid space(H5Dget_space(d), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(space);
        std::vector<hsize_t> dims(rank > 0 ? rank : 0);
        if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
        if (!expect.empty() && dims != expect) {
            std::string got, want;
            for (auto v : dims) got += (got.empty() ? "" : " x ") + std::to_string(v);
            for (auto v : expect) want += (want.empty() ? "" : " x ") + std::to_string(v);
            fail(fmt::format("dataset '{}' has shape [{}], expected [{}]", name, got.empty() ? "scalar" : got, want));
        }
        std::size_t n = 1;
        for (auto v : dims) if (v > 100000000u || (n *= v) > 100000000u) fail(fmt::format("dataset '{}' is too large (more than 1e8 numbers)", name));
        if (const std::string why = detail::datasetSizeProblem(d, n); !why.empty()) fail(fmt::format("dataset '{}' {}", name, why));
        std::vector<double> out(n);
        if (n && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
            fail(fmt::format("dataset '{}' cannot be read (truncated or corrupted file)", name));
        return out;
    }
    std::vector<double> optionalPerV(const char* group, const char* name, hsize_t nV) const {
        if (!hasDataset(file_, group)) return {};
        Hid g(H5Gopen2(file_, group, H5P_DEFAULT), H5Gclose);
        if (!g.ok()) fail(fmt::format("group '{}' cannot be opened", group));
        if (!hasDataset(g, name)) return {};
        return dataset(g, name, {nV});
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw Error(fmt::format("{}: not a valid Whirl TM file: {}", path_, what));
    }

private:
    hid_t file_;
    std::string path_;
};

std::string joinLines(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "\n" : "") + v[i];
    return s;
}
std::vector<std::string> splitLines(const std::string& s) {
    std::vector<std::string> out;
    if (s.empty()) return out;
    std::size_t a = 0;
    for (;;) {
        const std::size_t b = s.find('\n', a);
        out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
        if (b == std::string::npos) break;
        a = b + 1;
    }
    return out;
}

}  // namespace

void writeTmFile(const std::string& path, const TransferMatrixSet& tm_in) {
    const std::lock_guard<std::recursive_mutex> hdf5_lock(detail::hdf5Mutex());  // libhdf5 is not thread-safe
    TransferMatrixSet tm = tm_in;
    if (tm.whirl_version.empty()) tm.whirl_version = whirl::version();
    if (tm.model_hash.empty() && !tm.model_text.empty()) tm.model_hash = hashText(tm.model_text);
    tm.validate(path);
    tm.validateAttributes(path);
    const QuietHdf5 quiet;
    {
        // attributes in dense storage (HDF5 1.8 format) when an embedded text exceeds the 64 KiB limit of
        // compact attributes
        Hid fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose), fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
        std::size_t longest = joinLines(tm.operations).size();
        for (const std::string* t : {&tm.model_text, &tm.inputs, &tm.model_file}) longest = std::max(longest, t->size());
        if (longest > 60000) {  // only then: other files keep the original (byte-identical) layout
            H5Pset_attr_phase_change(fcpl, 0, 0);
            H5Pset_obj_track_times(fcpl, 0);  // no times in the root group's header: byte-identical files
            H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
        }
        detail::MemoryFile file(path, fcpl, fapl);  // written to `path` by commit() (hdf5_lock.hpp)
        Writer w(file, path);
        const hsize_t nV = tm.nV(), nf = tm.nf();
        w.dataset(file, "V", {nV}, tm.V.data());
        w.dataset(file, "freq", {nf}, tm.freq.data());
        std::vector<double> re(tm.H.size()), im(tm.H.size());
        for (std::size_t k = 0; k < tm.H.size(); ++k) {
            re[k] = tm.H[k].real();
            im[k] = tm.H[k].imag();
        }
        w.dataset(file, "H_re", {nV, nf, 6, 6}, re.data());
        w.dataset(file, "H_im", {nV, nf, 6, 6}, im.data());
        auto group = [&](const char* gname, const std::vector<std::pair<const char*, const std::vector<double>*>>& sets) {
            bool any = false;
            for (const auto& s : sets) any = any || !s.second->empty();
            if (!any) return;
            Hid gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
            H5Pset_obj_track_times(gcpl, 0);
            Hid g(H5Gcreate2(file, gname, H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
            w.check(g.ok(), gname);
            for (const auto& s : sets)
                if (!s.second->empty()) w.dataset(g, s.first, {nV}, s.second->data());
        };
        group("trim", {{"pitch_075", &tm.trim_pitch_075},
                       {"thrust", &tm.trim_thrust},
                       {"torque", &tm.trim_torque},
                       {"power", &tm.trim_power},
                       {"converged", &tm.trim_converged},
                       {"blade_max_real", &tm.trim_blade_max_real},
                       {"blade_freq", &tm.trim_blade_freq}});
        group("quality", {{"linearity", &tm.quality_linearity},
                          {"end_residual", &tm.quality_end_residual},
                          {"mirror_error", &tm.quality_mirror_error},
                          {"low_frequency_error", &tm.quality_low_frequency_error},
                          {"periodic_remainder", &tm.quality_periodic_remainder},
                          {"linear_deviation", &tm.quality_linear_deviation}});
        w.str("format", kFormat);
        w.num("format_version", kFormatVersion);
        w.str("frame", tm.frame);
        w.str("units", tm.units);
        w.str("dof_order", tm.dof_order);
        w.str("load_order", tm.load_order);
        w.str("load_sign", tm.load_sign);
        w.str("rotation", tm.rotation);
        w.num("omega_rad_s", tm.omega);
        w.num("rho_kg_m3", tm.rho);
        w.str("blade_variant", tm.blade_variant);
        w.num("k_scale", tm.k_scale);
        w.num("m_scale", tm.m_scale);
        w.num("n_modes", tm.n_modes);
        w.str("trim_law", tm.trim_law);
        w.str("pulse_shape", tm.pulse_shape);
        w.num("pulse_amplitude", tm.pulse_amplitude);
        w.num("pulse_width_s", tm.pulse_width);
        w.num("pulse_samples_per_width", tm.pulse_samples_per_width);
        w.num("pulse_record_widths", tm.pulse_record_widths);
        w.num("f_max_hz", tm.f_max);
        w.num("mass_removed", tm.mass_removed ? 1.0 : 0.0);
        w.num("gyroscopic_included", tm.gyroscopic_included ? 1.0 : 0.0);
        w.str("mask", tm.mask);
        w.str("operations", joinLines(tm.operations));
        w.str("inputs", tm.inputs);
        w.str("model_file", tm.model_file);
        w.str("model_text", tm.model_text);
        w.str("model_hash", tm.model_hash);
        w.str("whirl_version", tm.whirl_version);
        w.str("H_checksum", checksum(tm.H));
        w.str("checksum", dataChecksum(tm, kFormatVersion));
        w.str("trim_checksum", trimChecksum(tm));
        file.commit();
    }
}

std::string hChecksum(const std::vector<std::complex<double>>& H) { return checksum(H); }

std::string dataChecksum(const TransferMatrixSet& t, int format_version) {
    // native doubles: little-endian on every Debian target, as H_checksum
    ChecksumBytes f;
    for (double v : t.V) f.num(v);
    for (double v : t.freq) f.num(v);
    for (const auto& z : t.H) f.num(z.real());
    for (const auto& z : t.H) f.num(z.imag());
    f.num(t.rho);
    f.num(t.omega);
    f.num(t.mass_removed ? 1.0 : 0.0);
    f.num(t.gyroscopic_included ? 1.0 : 0.0);
    f.text(t.frame);
    f.text(t.units);
    f.text(t.rotation);
    f.text(t.mask);
    if (format_version >= 2) {  // what H means: the DOF and load order and the load sign
        f.text(t.dof_order);
        f.text(t.load_order);
        f.text(t.load_sign);
    }
    return f.hex();
}

namespace {
// The TM set in the open file `file` (read from `path`), validated; no lock taken (see readTmFile).
TransferMatrixSet parseTmFile(hid_t file, const std::string& path) {
    const Reader r(file, path);
    if (!r.hasAttr("format") || r.str("format") != kFormat)
        r.fail(fmt::format("no attribute format = \"{}\" (the file was not written by Whirl)", kFormat));
    const double ver = r.num("format_version");
    if (ver != kFormatVersion && ver != 1.0)
        r.fail(fmt::format("format_version {} is not supported by Whirl {} (reads versions 1 and {})", ver, whirl::version(),
                           kFormatVersion));
    const int version = static_cast<int>(ver);
    TransferMatrixSet tm;
    tm.V = r.dataset(file, "V", {});
    tm.freq = r.dataset(file, "freq", {});
    if (tm.V.empty() || tm.freq.empty()) r.fail("V and freq must be non-empty one-dimensional datasets");
    const hsize_t nV = tm.V.size(), nf = tm.freq.size();
    if (r.dataset(file, "V", {nV}).size() != nV || r.dataset(file, "freq", {nf}).size() != nf)
        r.fail("V and freq must be one-dimensional");
    const std::vector<double> re = r.dataset(file, "H_re", {nV, nf, 6, 6}), im = r.dataset(file, "H_im", {nV, nf, 6, 6});
    tm.H.resize(re.size());
    for (std::size_t k = 0; k < re.size(); ++k) tm.H[k] = {re[k], im[k]};
    tm.trim_pitch_075 = r.optionalPerV("trim", "pitch_075", nV);
    tm.trim_thrust = r.optionalPerV("trim", "thrust", nV);
    tm.trim_torque = r.optionalPerV("trim", "torque", nV);
    tm.trim_power = r.optionalPerV("trim", "power", nV);
    tm.trim_converged = r.optionalPerV("trim", "converged", nV);
    tm.trim_blade_max_real = r.optionalPerV("trim", "blade_max_real", nV);
    tm.trim_blade_freq = r.optionalPerV("trim", "blade_freq", nV);
    tm.quality_linearity = r.optionalPerV("quality", "linearity", nV);
    tm.quality_end_residual = r.optionalPerV("quality", "end_residual", nV);
    tm.quality_mirror_error = r.optionalPerV("quality", "mirror_error", nV);
    tm.quality_low_frequency_error = r.optionalPerV("quality", "low_frequency_error", nV);
    tm.quality_periodic_remainder = r.optionalPerV("quality", "periodic_remainder", nV);
    tm.quality_linear_deviation = r.optionalPerV("quality", "linear_deviation", nV);
    tm.frame = r.str("frame");
    tm.units = r.str("units");
    tm.dof_order = r.str("dof_order");
    tm.load_order = r.str("load_order");
    tm.load_sign = r.str("load_sign");
    tm.rotation = r.str("rotation");
    tm.omega = r.num("omega_rad_s");
    tm.rho = r.num("rho_kg_m3");
    tm.blade_variant = r.str("blade_variant");
    tm.k_scale = r.num("k_scale");
    tm.m_scale = r.num("m_scale");
    tm.n_modes = static_cast<int>(r.num("n_modes"));
    tm.trim_law = r.str("trim_law");
    tm.pulse_shape = r.str("pulse_shape");
    tm.pulse_amplitude = r.num("pulse_amplitude");
    tm.pulse_width = r.num("pulse_width_s");
    tm.pulse_samples_per_width = r.num("pulse_samples_per_width");
    tm.pulse_record_widths = r.num("pulse_record_widths");
    tm.f_max = r.num("f_max_hz");
    auto flag = [&](const char* name) {
        const double v = r.num(name);
        if (v != 0.0 && v != 1.0) r.fail(fmt::format("attribute {} must be 0 or 1 (got {})", name, v));
        return v == 1.0;
    };
    tm.mass_removed = flag("mass_removed");
    tm.gyroscopic_included = flag("gyroscopic_included");
    {
        const double n = r.num("n_modes");
        if (!(n >= 0.0 && n <= 1e6 && n == std::floor(n))) r.fail(fmt::format("attribute n_modes must be an integer >= 0 (got {})", n));
    }
    tm.mask = r.str("mask");
    tm.operations = splitLines(r.str("operations"));
    tm.inputs = r.str("inputs");
    tm.model_file = r.str("model_file");
    tm.model_text = r.str("model_text");
    tm.model_hash = r.str("model_hash");
    tm.whirl_version = r.str("whirl_version");
    if (checksum(tm.H) != r.str("H_checksum")) r.fail("H_checksum does not match H_re/H_im (the data were altered or corrupted)");
    // format 2 carries its whole protection: a file without it was altered (format 1 files written before the
    // checksum and trim_checksum attributes existed keep them optional, and checksum_scope says "H")
    if (version >= 2)
        for (const char* a : {"checksum", "trim_checksum"})
            if (!r.hasAttr(a))
                r.fail(fmt::format("attribute '{}' is missing: a format-{} file carries it (its protection was removed, or the file "
                                   "was not written by Whirl)",
                                   a, version));
    if (r.hasAttr("checksum")) {
        if (dataChecksum(tm, version) != r.str("checksum"))
            r.fail(fmt::format("checksum does not match the data and attributes it covers (V, freq, H, rho_kg_m3, omega_rad_s, "
                               "mass_removed, gyroscopic_included, frame, units, rotation, mask{}): the file was altered or corrupted",
                               version >= 2 ? ", dof_order, load_order, load_sign" : ""));
        tm.checksum_scope = "all";
    } else {
        tm.checksum_scope = "H";  // format 1, written before the `checksum` attribute: only H is protected
    }
    if (r.hasAttr("trim_checksum")) {
        if (trimChecksum(tm) != r.str("trim_checksum"))
            r.fail("trim_checksum does not match the trim datasets (pitch_075, thrust, torque, power, converged): the file was "
                   "altered or corrupted");
        tm.trim_checksum_verified = true;
    }
    if (!tm.model_text.empty() && hashText(tm.model_text) != tm.model_hash)
        r.fail("model_hash does not match the embedded model_text");
    try {
        tm.validate(path);
        tm.validateAttributes(path);
    } catch (const Error& e) {
        r.fail(e.what() + path.size() + 2);  // strip the "PATH: " prefix of validate's message
    }
    return tm;
}

// Every member of a TM set once, in one order: the result of a read crosses from the child process packed
// (hdf5_lock.hpp). A member added to TransferMatrixSet must be added here; the size check below says so.
template <class T, class F>
void eachMember(T& t, F&& f) {
    for (auto* v : {&t.V, &t.freq, &t.trim_pitch_075, &t.trim_thrust, &t.trim_torque, &t.trim_power, &t.trim_converged,
                    &t.trim_blade_max_real, &t.trim_blade_freq, &t.quality_linearity, &t.quality_end_residual,
                    &t.quality_mirror_error, &t.quality_low_frequency_error, &t.quality_periodic_remainder,
                    &t.quality_linear_deviation})
        f(*v);
    f(t.H);
    for (auto* v : {&t.frame, &t.units, &t.dof_order, &t.load_order, &t.load_sign, &t.rotation, &t.blade_variant, &t.trim_law,
                    &t.pulse_shape, &t.mask, &t.inputs, &t.model_file, &t.model_text, &t.model_hash, &t.whirl_version,
                    &t.checksum_scope})
        f(*v);
    for (auto* v : {&t.omega, &t.rho, &t.k_scale, &t.m_scale, &t.pulse_amplitude, &t.pulse_width, &t.pulse_samples_per_width,
                    &t.pulse_record_widths, &t.f_max})
        f(*v);
    f(t.n_modes);
    for (auto* v : {&t.mass_removed, &t.gyroscopic_included, &t.trim_checksum_verified}) f(*v);
    f(t.operations);
}
#if defined(__GLIBCXX__) && defined(__LP64__)
// 16 vectors, 16 strings, 9 doubles, an int, 3 bools and the operations list with libstdc++ on 64-bit Debian
static_assert(sizeof(TransferMatrixSet) == 1016, "a member was added to tm::TransferMatrixSet: add it to eachMember (tm_file.cpp) too");
#endif

struct Pack {
    detail::Packer& p;
    void operator()(const std::vector<double>& v) { p.nums(v); }
    void operator()(const std::vector<std::complex<double>>& v) {
        p.u64(2 * v.size());  // read back as one list of numbers: re, im, re, im, ...
        for (const auto& z : v) p.num(z.real()), p.num(z.imag());
    }
    void operator()(const std::string& v) { p.text(v); }
    void operator()(double v) { p.num(v); }
    void operator()(int v) { p.num(v); }
    void operator()(bool v) { p.num(v ? 1.0 : 0.0); }
    void operator()(const std::vector<std::string>& v) {
        p.u64(v.size());
        for (const auto& x : v) p.text(x);
    }
};
struct Unpack {
    detail::Unpacker& u;
    void operator()(std::vector<double>& v) { v = u.nums(); }
    void operator()(std::vector<std::complex<double>>& v) {
        const std::vector<double> re_im = u.nums();
        v.resize(re_im.size() / 2);
        for (std::size_t k = 0; k < v.size(); ++k) v[k] = {re_im[2 * k], re_im[2 * k + 1]};
    }
    void operator()(std::string& v) { v = u.text(); }
    void operator()(double& v) { v = u.num(); }
    void operator()(int& v) { v = static_cast<int>(u.num()); }
    void operator()(bool& v) { v = u.num() != 0.0; }
    void operator()(std::vector<std::string>& v) {
        v.resize(static_cast<std::size_t>(std::min<std::uint64_t>(u.u64(), 1u << 20)));
        for (auto& x : v) x = u.text();
    }
};
}  // namespace

TransferMatrixSet readTmFile(const std::string& path) {
    // libhdf5 reads the file in a child process; the set comes back packed (hdf5_lock.hpp)
    const std::string packed = detail::readInChild(
        [&] {
            const QuietHdf5 quiet;
            const std::string bytes = detail::readHdf5Bytes(path, "Whirl TM file");
            Hid file(detail::openImage(bytes, path), H5Fclose);
            if (!file.ok()) throw Error(fmt::format("{}: not a valid Whirl TM file: HDF5 cannot open it (truncated or corrupted)", path));
            TransferMatrixSet t = parseTmFile(file, path);
            detail::Packer p;
            eachMember(t, Pack{p});
            return p.bytes();
        },
        path);
    TransferMatrixSet t;
    detail::Unpacker u(packed, path);
    eachMember(t, Unpack{u});
    if (!u.done()) throw Error(fmt::format("{}: the read of the TM file came back inconsistent", path));
    return t;
}

bool isTmFile(const std::string& path) {
    try {
        return h5::readStringAttribute(path, "format") == kFormat;
    } catch (const Error&) {
        return false;
    }
}

}  // namespace whirl::tm
