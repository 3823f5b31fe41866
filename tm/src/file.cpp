// TM files in HDF5 (see file.hpp for the layout), generated from the one table of a TM set's members
// (TransferMatrixSet::members, set.hpp) on the HDF5 layer of whirl/hdf5_layer.hpp.
#include "whirl/tm/file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "whirl/checksum.hpp"
#include "whirl/error.hpp"
#include "whirl/hdf5_io.hpp"
#include "whirl/hdf5_layer.hpp"
#include "whirl/io.hpp"

namespace whirl::tm {

namespace {

using detail::Hid;
using detail::QuietHdf5;
using detail::ReadProblem;

template <class T>
using Plain = std::decay_t<T>;

std::string checksum(const std::vector<std::complex<double>>& H) {
    // the bytes of H_re then H_im as stored
    ChecksumBytes f;
    for (const auto& z : H) f.num(z.real());
    for (const auto& z : H) f.num(z.imag());
    return f.hex();
}

// over the per-speed datasets of the trim that trim_checksum covers (each with its length, so an empty one is distinct)
std::string trimChecksum(const TransferMatrixSet& t) {
    ChecksumBytes f;
    TransferMatrixSet::members(t, [&](const Member& m, const auto& v) {
        if constexpr (std::is_same_v<Plain<decltype(v)>, std::vector<double>>)
            if (m.trim_checksum) {
                f.num(static_cast<double>(v.size()));
                for (double x : v) f.num(x);
            }
    });
    return f.hex();
}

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

// "trim/thrust" -> ("trim", "thrust")
std::pair<std::string, std::string> groupAndName(const char* path) {
    const std::string p(path);
    const std::size_t slash = p.find('/');
    return {p.substr(0, slash), p.substr(slash + 1)};
}

// ---- writing ----
class Writer {
public:
    Writer(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}
    void str(const char* name, const std::string& v) { check(detail::writeStringAttribute(file_, name, v), name); }
    void num(const char* name, double v) { check(detail::writeNumberAttribute(file_, name, v), name); }
    void dataset(hid_t loc, const char* name, const std::vector<hsize_t>& dims, const double* data) {
        check(detail::writeDataset(loc, name, dims, data, H5P_DEFAULT, false), name);
    }
    void check(bool ok, const char* what) const {
        if (!ok) throw Error(fmt::format("{}: cannot write '{}' to the HDF5 file", path_, what));
    }
    // the attribute of member `m`
    template <class T>
    void attribute(const Member& m, const T& v) {
        if constexpr (std::is_same_v<T, std::string>) str(m.name, v);
        else if constexpr (std::is_same_v<T, std::vector<std::string>>) str(m.name, joinLines(v));
        else if constexpr (std::is_same_v<T, bool>) num(m.name, v ? 1.0 : 0.0);
        else if constexpr (std::is_arithmetic_v<T>) num(m.name, static_cast<double>(v));
        else throw std::logic_error(std::string("TransferMatrixSet::members: ") + m.name + " cannot be an attribute");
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
        std::string v;
        switch (detail::readStringAttribute(file_, name, v)) {
            case ReadProblem::None: return v;
            case ReadProblem::Missing: fail(fmt::format("attribute '{}' is missing", name));
            case ReadProblem::Unreadable: fail(fmt::format("attribute '{}' cannot be read", name));
            default: fail(fmt::format("attribute '{}' must be a string", name));
        }
    }
    double num(const char* name) const {
        double v = 0;
        switch (detail::readNumberAttribute(file_, name, v)) {
            case ReadProblem::None: return v;
            case ReadProblem::Missing: fail(fmt::format("attribute '{}' is missing", name));
            case ReadProblem::Unreadable: fail(fmt::format("attribute '{}' cannot be read", name));
            default: fail(fmt::format("attribute '{}' must be one number", name));
        }
    }
    // the attribute of member `m` into v
    template <class T>
    void attribute(const Member& m, T& v) const {
        if constexpr (std::is_same_v<T, std::string>) {
            v = str(m.name);
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            v = splitLines(str(m.name));
        } else if constexpr (std::is_same_v<T, bool>) {
            const double x = num(m.name);
            if (x != 0.0 && x != 1.0) fail(fmt::format("attribute {} must be 0 or 1 (got {})", m.name, x));
            v = x == 1.0;
        } else if constexpr (std::is_same_v<T, int>) {
            const double x = num(m.name);
            if (!(x >= 0.0 && x <= 1e6 && x == std::floor(x))) fail(fmt::format("attribute {} must be an integer >= 0 (got {})", m.name, x));
            v = static_cast<int>(x);
        } else if constexpr (std::is_same_v<T, double>) {
            v = num(m.name);
        } else {
            throw std::logic_error(std::string("TransferMatrixSet::members: ") + m.name + " cannot be an attribute");
        }
    }
    // the dataset `name` of `loc`, of the shape `expect` (any shape when empty)
    std::vector<double> dataset(hid_t loc, const char* name, const std::vector<hsize_t>& expect, std::vector<hsize_t>* shape = nullptr) const {
        detail::NumbersRead got = detail::readNumbers(loc, name, 100000000u, [&](const std::vector<hsize_t>& dims) {
            if (!expect.empty() && dims != expect) fail(fmt::format("dataset '{}' has shape [{}], expected [{}]", name, shapeText(dims), shapeText(expect)));
        });
        switch (got.problem) {
            case ReadProblem::None: break;
            case ReadProblem::Missing: fail(fmt::format("dataset '{}' is missing", name));
            case ReadProblem::TooLarge: fail(fmt::format("dataset '{}' is too large (more than 1e8 numbers)", name));
            case ReadProblem::Damaged: fail(fmt::format("dataset '{}' {}", name, got.why));
            case ReadProblem::Unreadable: fail(fmt::format("dataset '{}' cannot be read (truncated or corrupted file)", name));
            default: fail(fmt::format("dataset '{}' cannot be opened", name));
        }
        if (shape) *shape = got.dims;
        return std::move(got.data);
    }
    std::vector<double> optionalPerV(const char* path, hsize_t nV) const {
        const auto [group, name] = groupAndName(path);
        if (!detail::hasLink(file_, group.c_str())) return {};
        Hid g(H5Gopen2(file_, group.c_str(), H5P_DEFAULT), H5Gclose);
        if (!g.ok()) fail(fmt::format("group '{}' cannot be opened", group));
        if (!detail::hasLink(g, name.c_str())) return {};
        return dataset(g, name.c_str(), {nV});
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw Error(fmt::format("{}: not a valid Whirl TM file: {}", path_, what));
    }
    static std::string shapeText(const std::vector<hsize_t>& dims) {
        std::string s;
        for (auto v : dims) s += (s.empty() ? "" : " x ") + std::to_string(v);
        return s.empty() ? "scalar" : s;
    }

private:
    hid_t file_;
    std::string path_;
};

}  // namespace

void writeTmFile(const std::string& path, const TransferMatrixSet& tm_in) {
    const std::lock_guard<std::recursive_mutex> hdf5_lock(detail::hdf5Mutex());  // libhdf5 is not thread-safe
    TransferMatrixSet tm = tm_in;
    if (tm.whirl_version.empty()) tm.whirl_version = whirl::version();
    if (tm.model_hash.empty() && !tm.model_text.empty()) tm.model_hash = hashText(tm.model_text);
    tm.validate(path);
    tm.validateAttributes(path);
    const QuietHdf5 quiet;
    // the longest text attribute (dense attribute storage above 64 KiB: MemoryFile) and the groups that hold data
    std::size_t longest = 0;
    std::map<std::string, bool> group_used;
    TransferMatrixSet::members(tm, [&](const Member& m, const auto& v) {
        using T = Plain<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>) {
            if (m.store == Store::Attribute) longest = std::max(longest, v.size());
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            if (m.store == Store::Attribute) longest = std::max(longest, joinLines(v).size());
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            if (m.store == Store::PerSpeed) group_used[groupAndName(m.name).first] |= !v.empty();
        }
    });
    {
        detail::MemoryFile file(path, longest);  // written to `path` by commit() (hdf5_layer.hpp)
        Writer w(file, path);
        const hsize_t nV = tm.nV(), nf = tm.nf();
        // the group being written (closed before the next one is created: the layout of the files written so far)
        std::string group_name;
        std::unique_ptr<Hid> group;
        std::set<std::string> created;
        // the datasets, in the order of the table
        TransferMatrixSet::members(tm, [&](const Member& m, const auto& v) {
            using T = Plain<decltype(v)>;
            if constexpr (std::is_same_v<T, std::vector<std::complex<double>>>) {
                std::vector<double> re(v.size()), im(v.size());
                for (std::size_t k = 0; k < v.size(); ++k) {
                    re[k] = v[k].real();
                    im[k] = v[k].imag();
                }
                const std::string name(m.name);
                w.dataset(file, (name + "_re").c_str(), {nV, nf, 6, 6}, re.data());
                w.dataset(file, (name + "_im").c_str(), {nV, nf, 6, 6}, im.data());
            } else if constexpr (std::is_same_v<T, std::vector<double>>) {
                if (m.store == Store::Data) {
                    w.dataset(file, m.name, {static_cast<hsize_t>(v.size())}, v.data());
                } else if (m.store == Store::PerSpeed) {
                    const auto [gname, name] = groupAndName(m.name);
                    if (!group_used[gname]) return;
                    if (!group || gname != group_name) {
                        group.reset();
                        if (created.insert(gname).second) {
                            Hid gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
                            H5Pset_obj_track_times(gcpl, 0);
                            group = std::make_unique<Hid>(H5Gcreate2(file, gname.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
                        } else {
                            group = std::make_unique<Hid>(H5Gopen2(file, gname.c_str(), H5P_DEFAULT), H5Gclose);
                        }
                        group_name = gname;
                        w.check(group->ok(), gname.c_str());
                    }
                    if (!v.empty()) w.dataset(*group, name.c_str(), {nV}, v.data());
                }
            }
        });
        group.reset();
        // the attributes: the format, the members', then the checksums
        w.str("format", kFormat);
        w.num("format_version", kFormatVersion);
        TransferMatrixSet::members(tm, [&](const Member& m, const auto& v) {
            if (m.store == Store::Attribute) w.attribute(m, v);
        });
        w.str("H_checksum", checksum(tm.H));
        w.str("checksum", dataChecksum(tm, kFormatVersion));
        w.str("trim_checksum", trimChecksum(tm));
        file.commit();
    }
}

std::string hChecksum(const std::vector<std::complex<double>>& H) { return checksum(H); }

std::string dataChecksum(const TransferMatrixSet& t, int format_version) {
    // the members with a place in `checksum`, in the order of their places; native doubles: little-endian on every
    // Debian target, as H_checksum
    std::vector<std::pair<int, std::function<void(ChecksumBytes&)>>> covered;
    TransferMatrixSet::members(t, [&](const Member& m, const auto& v) {
        using T = Plain<decltype(v)>;
        if (m.checksum <= 0 || format_version < m.checksum_since) return;
        covered.emplace_back(m.checksum, [&v](ChecksumBytes& f) {
            if constexpr (std::is_same_v<T, std::vector<double>>) {
                for (double x : v) f.num(x);
            } else if constexpr (std::is_same_v<T, std::vector<std::complex<double>>>) {
                for (const auto& z : v) f.num(z.real());
                for (const auto& z : v) f.num(z.imag());
            } else if constexpr (std::is_same_v<T, std::string>) {
                f.text(v);
            } else if constexpr (std::is_same_v<T, bool>) {
                f.num(v ? 1.0 : 0.0);
            } else if constexpr (std::is_arithmetic_v<T>) {
                f.num(static_cast<double>(v));
            } else {
                throw std::logic_error("TransferMatrixSet::members: a checksum place on a member without bytes");
            }
        });
    });
    std::stable_sort(covered.begin(), covered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    ChecksumBytes f;
    for (const auto& c : covered) c.second(f);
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
    // the speeds and frequencies first: they give the shapes of the rest
    std::vector<hsize_t> shape_V, shape_f;
    tm.V = r.dataset(file, "V", {}, &shape_V);
    tm.freq = r.dataset(file, "freq", {}, &shape_f);
    if (tm.V.empty() || tm.freq.empty()) r.fail("V and freq must be non-empty one-dimensional datasets");
    const hsize_t nV = tm.V.size(), nf = tm.freq.size();
    if (shape_V != std::vector<hsize_t>{nV})
        r.fail(fmt::format("dataset 'V' has shape [{}], expected [{}]", Reader::shapeText(shape_V), nV));
    if (shape_f != std::vector<hsize_t>{nf})
        r.fail(fmt::format("dataset 'freq' has shape [{}], expected [{}]", Reader::shapeText(shape_f), nf));
    TransferMatrixSet::members(tm, [&](const Member& m, auto& v) {
        using T = Plain<decltype(v)>;
        if constexpr (std::is_same_v<T, std::vector<std::complex<double>>>) {
            const std::string name(m.name);
            const std::vector<double> re = r.dataset(file, (name + "_re").c_str(), {nV, nf, 6, 6}),
                                      im = r.dataset(file, (name + "_im").c_str(), {nV, nf, 6, 6});
            v.resize(re.size());
            for (std::size_t k = 0; k < re.size(); ++k) v[k] = {re[k], im[k]};
        } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            if (m.store == Store::PerSpeed) v = r.optionalPerV(m.name, nV);  // V and freq: above
        }
    });
    TransferMatrixSet::members(tm, [&](const Member& m, auto& v) {
        if (m.store == Store::Attribute) r.attribute(m, v);
    });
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

// The members of a TM set, packed for the way back from the reading child process (hdf5_layer.hpp), all of them in
// the order of the table.
struct Pack {
    detail::Packer& p;
    template <class T>
    void operator()(const Member&, const T& v) {
        if constexpr (std::is_same_v<T, std::vector<double>>) {
            p.nums(v);
        } else if constexpr (std::is_same_v<T, std::vector<std::complex<double>>>) {
            p.u64(2 * v.size());  // read back as one list of numbers: re, im, re, im, ...
            for (const auto& z : v) p.num(z.real()), p.num(z.imag());
        } else if constexpr (std::is_same_v<T, std::string>) {
            p.text(v);
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            p.u64(v.size());
            for (const auto& x : v) p.text(x);
        } else if constexpr (std::is_same_v<T, bool>) {
            p.num(v ? 1.0 : 0.0);
        } else {
            static_assert(std::is_arithmetic_v<T>, "Pack: a member type without a packed form");
            p.num(static_cast<double>(v));
        }
    }
};
struct Unpack {
    detail::Unpacker& u;
    template <class T>
    void operator()(const Member&, T& v) {
        if constexpr (std::is_same_v<T, std::vector<double>>) {
            v = u.nums();
        } else if constexpr (std::is_same_v<T, std::vector<std::complex<double>>>) {
            const std::vector<double> re_im = u.nums();
            v.resize(re_im.size() / 2);
            for (std::size_t k = 0; k < v.size(); ++k) v[k] = {re_im[2 * k], re_im[2 * k + 1]};
        } else if constexpr (std::is_same_v<T, std::string>) {
            v = u.text();
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
            v.resize(static_cast<std::size_t>(std::min<std::uint64_t>(u.u64(), 1u << 20)));
            for (auto& x : v) x = u.text();
        } else if constexpr (std::is_same_v<T, bool>) {
            v = u.num() != 0.0;
        } else {
            v = static_cast<T>(u.num());
        }
    }
};
}  // namespace

TransferMatrixSet readTmFile(const std::string& path) {
    // libhdf5 reads the file in a child process; the set comes back packed (hdf5_layer.hpp)
    const std::string packed = detail::readInChild(
        [&] {
            const QuietHdf5 quiet;
            const std::string bytes = detail::readHdf5Bytes(path, "Whirl TM file");
            Hid file(detail::openImage(bytes, path), H5Fclose);
            if (!file.ok()) throw Error(fmt::format("{}: not a valid Whirl TM file: HDF5 cannot open it (truncated or corrupted)", path));
            const TransferMatrixSet t = parseTmFile(file, path);
            detail::Packer p;
            TransferMatrixSet::members(t, Pack{p});
            return p.bytes();
        },
        path);
    TransferMatrixSet t;
    detail::Unpacker u(packed, path);
    TransferMatrixSet::members(t, Unpack{u});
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
