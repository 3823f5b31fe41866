#include "whirl/hdf5_io.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/io.hpp"
#include "hdf5_lock.hpp"

namespace whirl::detail {

namespace {
// Bob Jenkins' lookup3 hashlittle (public domain), the checksum of HDF5's metadata (H5_checksum_lookup3)
std::uint32_t lookup3(const unsigned char* k, std::size_t length, std::uint32_t initval) {
    auto rot = [](std::uint32_t x, int n) { return (x << n) | (x >> (32 - n)); };
    std::uint32_t a, b, c;
    a = b = c = 0xdeadbeefu + static_cast<std::uint32_t>(length) + initval;
    auto word = [&](std::size_t i) {
        return static_cast<std::uint32_t>(k[i]) | static_cast<std::uint32_t>(k[i + 1]) << 8 | static_cast<std::uint32_t>(k[i + 2]) << 16 |
               static_cast<std::uint32_t>(k[i + 3]) << 24;
    };
    while (length > 12) {
        a += word(0), b += word(4), c += word(8);
        a -= c, a ^= rot(c, 4), c += b;
        b -= a, b ^= rot(a, 6), a += c;
        c -= b, c ^= rot(b, 8), b += a;
        a -= c, a ^= rot(c, 16), c += b;
        b -= a, b ^= rot(a, 19), a += c;
        c -= b, c ^= rot(b, 4), b += a;
        k += 12, length -= 12;
    }
    if (length == 0) return c;
    unsigned char tail[12] = {0};
    std::memcpy(tail, k, length);
    k = tail;
    a += word(0), b += word(4), c += word(8);
    c ^= b, c -= rot(b, 14);
    a ^= c, a -= rot(c, 11);
    b ^= a, b -= rot(a, 25);
    c ^= b, c -= rot(b, 16);
    a ^= c, a -= rot(c, 4);
    b ^= a, b -= rot(a, 14);
    c ^= b, c -= rot(b, 24);
    return c;
}

// H5Fget_file_image of libhdf5 1.10.8 clears the "open for writing" flag in the image of a version 2/3 superblock
// (files with dense attributes: HDF5 1.8 format) but keeps the checksum of the flagged superblock, so that no
// HDF5 can open the file ("incorrect metadata checksum"): recompute the checksum of the image's superblock.
void repairSuperblockChecksum(std::string& img) {
    if (img.size() < 12 || img.compare(0, 4, "\x89HDF") != 0 || static_cast<unsigned char>(img[8]) < 2) return;  // v0/1: none
    const std::size_t o = static_cast<unsigned char>(img[9]), n = 12 + 4 * o;  // signature .. root object header
    if (n + 4 > img.size()) return;
    const std::uint32_t sum = lookup3(reinterpret_cast<const unsigned char*>(img.data()), n, 0);
    for (int i = 0; i < 4; ++i) img[n + i] = static_cast<char>((sum >> (8 * i)) & 0xff);
}
}  // namespace

MemoryFile::MemoryFile(std::string path, hid_t fcpl, hid_t fapl) : path_(std::move(path)) {
    Hid access(fapl == H5P_DEFAULT ? H5Pcreate(H5P_FILE_ACCESS) : H5Pcopy(fapl), H5Pclose);
    if (!access.ok() || H5Pset_fapl_core(access, 1 << 20, 0) < 0)
        throw Error(fmt::format("{}: cannot set up the HDF5 file in memory", path_));
    // a name unique in the process: HDF5 refuses to create a file of the name of one it holds open
    id_ = H5Fcreate(uniqueTempName(path_).c_str(), H5F_ACC_TRUNC, fcpl, access);
    if (id_ < 0) throw Error(fmt::format("{}: cannot create the HDF5 file (in memory)", path_));
}

MemoryFile::~MemoryFile() {
    if (id_ >= 0) H5Fclose(id_);
}

void MemoryFile::commit() {
    std::string bytes;
    bool ok = H5Fflush(id_, H5F_SCOPE_GLOBAL) >= 0;
    const ssize_t n = ok ? H5Fget_file_image(id_, nullptr, 0) : -1;
    ok = n > 0;
    if (ok) {
        bytes.resize(static_cast<std::size_t>(n));
        ok = H5Fget_file_image(id_, bytes.data(), bytes.size()) == n;
    }
    const herr_t closed = H5Fclose(id_);
    id_ = -1;
    if (!ok || closed < 0) throw Error(fmt::format("{}: HDF5 could not complete the file (in memory)", path_));
    repairSuperblockChecksum(bytes);
    writeFileAtomic(path_, bytes);  // "PATH: cannot write the file (No space left on device)"
}

std::string readHdf5Bytes(const std::string& path, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
        throw Error(fmt::format("{}: not a regular file (a folder, FIFO or device cannot be a {})", path, what));
    const auto size = fs::file_size(path, ec);
    if (!ec && size > (std::uintmax_t{4} << 30))
        throw Error(fmt::format("{}: {} bytes: too large for a {} (at most 4 GiB)", path, size, what));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot open the {} for reading", path, what));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw Error(fmt::format("{}: cannot read the {}", path, what));
    std::string bytes = ss.str();
    // the HDF5 signature at offset 0, 512, 1024, 2048, ... (where the superblock may start)
    static const char sig[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
    for (std::size_t off = 0; off + 8 <= bytes.size(); off = off ? 2 * off : 512)
        if (std::memcmp(bytes.data() + off, sig, 8) == 0) return bytes;
    throw Error(what == "HDF5 file" ? fmt::format("{}: not an HDF5 file, or a truncated one", path)
                                    : fmt::format("{}: not a valid {}: not an HDF5 file, or a truncated one", path, what));
}

hid_t openImage(const std::string& bytes, const std::string& path) {
    Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fapl.ok() || H5Pset_fapl_core(fapl, 1 << 20, 0) < 0) return -1;
    if (H5Pset_file_image(fapl, const_cast<char*>(bytes.data()), bytes.size()) < 0) return -1;
    return H5Fopen(uniqueTempName(path).c_str(), H5F_ACC_RDONLY, fapl);
}

void Unpacker::fail() const { throw Error(fmt::format("{}: the read of the file came back incomplete", path_)); }

std::string readInChild(const std::function<std::string()>& read, const std::string& path) {
    auto reason = [](int err) { return std::error_code(err, std::generic_category()).message(); };
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(fmt::format("{}: cannot read the file ({})", path, reason(errno)));
    std::recursive_mutex& m = hdf5Mutex();
    m.lock();  // no thread of this process is inside libhdf5 while the child's copy of it is made
    const pid_t pid = ::fork();
    if (pid == 0) {
        // the child: a crash ends it with its signal (not in the handlers of sanitizers or libFuzzer), quietly
        ::close(fds[0]);
        for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) ::signal(sig, SIG_DFL);
        const int null = ::open("/dev/null", O_WRONLY);
        if (null >= 0) {
            ::dup2(null, 1);
            ::dup2(null, 2);
        }
        std::string out;
        try {
            out = "O" + read();
        } catch (const std::exception& e) {
            out = std::string("E") + e.what();
        } catch (...) {
            out = "E" + path + ": an unknown exception";
        }
        for (std::size_t done = 0; done < out.size();) {
            const ssize_t n = ::write(fds[1], out.data() + done, out.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) ::_exit(3);
            done += static_cast<std::size_t>(n);
        }
        ::_exit(0);  // no exit handlers (libhdf5's would close the parent's files)
    }
    const int fork_errno = errno;
    m.unlock();
    ::close(fds[1]);
    if (pid < 0) {
        ::close(fds[0]);
        throw Error(fmt::format("{}: cannot start the process that reads the file ({})", path, reason(fork_errno)));
    }
    std::string got;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        got.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && !got.empty()) {
        if (got[0] == 'O') return got.substr(1);
        if (got[0] == 'E') throw Error(got.substr(1));
    }
    throw Error(fmt::format("{}: a damaged file: reading it crashed the HDF5 library ({})", path,
                            WIFSIGNALED(status) ? std::string(strsignal(WTERMSIG(status)))
                                                : fmt::format("the reading process exited with {}", WEXITSTATUS(status))));
}

}  // namespace whirl::detail

namespace whirl::h5 {
namespace {
using detail::Hid;
constexpr std::size_t kMaxNumbers = 100000000;  // 1e8 numbers (800 MB) per dataset, as the OP4 reader's limit

// fn(file id) on the HDF5 file `file`, in a child process (hdf5_lock.hpp): fn returns its result packed
template <class F>
std::string inChild(const std::string& file, F fn) {
    return detail::readInChild(
        [&] {
            const detail::QuietHdf5 q;
            const std::string bytes = detail::readHdf5Bytes(file, "HDF5 file");
            Hid f(detail::openImage(bytes, file), H5Fclose);
            if (!f.ok()) throw Error(fmt::format("{}: HDF5 cannot open the file (truncated or corrupted)", file));
            return fn(f.id);
        },
        file);
}
}  // namespace

Dataset readDataset(const std::string& file, const std::string& name) {
    const std::string packed = inChild(file, [&](hid_t f) {
        Dataset out;
        if (H5Lexists(f, name.c_str(), H5P_DEFAULT) <= 0) throw Error(fmt::format("{}: no dataset '{}'", file, name));
        Hid d(H5Dopen2(f, name.c_str(), H5P_DEFAULT), H5Dclose);
        if (!d.ok()) throw Error(fmt::format("{}: no dataset '{}'", file, name));
        Hid sp(H5Dget_space(d), H5Sclose);
        const int rank = H5Sget_simple_extent_ndims(sp);
        if (rank < 1 || rank > 2) throw Error(fmt::format("{}: dataset '{}' must have rank 1 or 2 (got {})", file, name, rank));
        hsize_t dims[2] = {1, 1};
        H5Sget_simple_extent_dims(sp, dims, nullptr);
        out.dims = {static_cast<std::size_t>(dims[0]), rank == 2 ? static_cast<std::size_t>(dims[1]) : 1u};
        // the shape comes from the file: a damaged or hostile header may announce far more numbers than it
        // holds (a dataset without storage reads as fill values), so check before allocating (issue 13)
        if (out.dims[0] > kMaxNumbers || out.dims[1] > kMaxNumbers || out.dims[0] * out.dims[1] > kMaxNumbers)
            throw Error(fmt::format("{}: dataset '{}' is too large ({} x {} numbers, at most {})", file, name, out.dims[0],
                                    out.dims[1], kMaxNumbers));
        if (const std::string why = detail::datasetSizeProblem(d, out.dims[0] * out.dims[1]); !why.empty())
            throw Error(fmt::format("{}: dataset '{}' {}", file, name, why));
        out.data.resize(out.dims[0] * out.dims[1]);
        if (!out.data.empty() && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data.data()) < 0)
            throw Error(fmt::format("{}: dataset '{}' cannot be read as numbers", file, name));
        detail::Packer p;
        p.u64(out.dims[0]);
        p.u64(out.dims[1]);
        p.nums(out.data);
        return p.bytes();
    });
    detail::Unpacker u(packed, file);
    Dataset out;
    out.name = name;
    const std::uint64_t rows = u.u64(), cols = u.u64();
    out.dims = {static_cast<std::size_t>(rows), static_cast<std::size_t>(cols)};
    out.data = u.nums();
    if (!u.done() || out.data.size() != rows * cols) throw Error(fmt::format("{}: the read of dataset '{}' came back inconsistent", file, name));
    return out;
}

std::string readStringAttribute(const std::string& file, const std::string& name) {
    return inChild(file, [&](hid_t f) {
        if (H5Aexists(f, name.c_str()) <= 0) throw Error(fmt::format("{}: no attribute '{}'", file, name));
        Hid a(H5Aopen(f, name.c_str(), H5P_DEFAULT), H5Aclose);
        if (!a.ok()) throw Error(fmt::format("{}: no attribute '{}'", file, name));
        Hid t(H5Aget_type(a), H5Tclose);
        if (!t.ok() || H5Tget_class(t) != H5T_STRING) throw Error(fmt::format("{}: attribute '{}' is not a string", file, name));
        if (H5Tis_variable_str(t) > 0) {
            Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
            H5Tset_size(mem, H5T_VARIABLE);
            char* p = nullptr;
            const bool ok = H5Aread(a, mem, &p) >= 0 && p;
            const std::string out = ok ? std::string(p) : std::string();
            if (p) H5free_memory(p);
            if (!ok) throw Error(fmt::format("{}: attribute '{}' cannot be read", file, name));
            return out;
        }
        const std::size_t n = H5Tget_size(t);
        const H5T_str_t pad = H5Tget_strpad(t);
        // read the raw bytes with the file's own size and padding, then strip the padding ourselves (a memory
        // type of the same size with a null terminator would drop the last character of a null-padded string)
        Hid mem(H5Tcopy(t), H5Tclose);
        std::string buf(n, '\0');
        if (H5Aread(a, mem, buf.data()) < 0) throw Error(fmt::format("{}: attribute '{}' cannot be read", file, name));
        if (pad == H5T_STR_SPACEPAD) {
            while (!buf.empty() && buf.back() == ' ') buf.pop_back();
        } else {
            const std::size_t z = buf.find('\0');
            if (z != std::string::npos) buf.resize(z);
        }
        return buf;
    });
}

void writeFile(const std::string& file, const std::vector<Dataset>& datasets,
               const std::vector<std::pair<std::string, std::string>>& attributes) {
    const std::lock_guard<std::recursive_mutex> hdf5_lock(detail::hdf5Mutex());  // libhdf5 is not thread-safe
    const detail::QuietHdf5 q;
    // attributes in dense storage (HDF5 1.8 format) when one is longer than a compact attribute may be (64 KiB):
    // the model texts Whirl embeds may be
    Hid fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose), fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    std::size_t longest = 0;
    for (const auto& kv : attributes) longest = std::max(longest, kv.second.size());
    if (longest > 60000) {  // only then (other files keep the original layout)
        H5Pset_attr_phase_change(fcpl, 0, 0);
        H5Pset_obj_track_times(fcpl, 0);
        H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
    }
    detail::MemoryFile f(file, fcpl, fapl);
    bool ok = true;
    {
        Hid lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
        H5Pset_create_intermediate_group(lcpl, 1);
        for (const auto& ds : datasets) {
            std::vector<hsize_t> dims(ds.dims.begin(), ds.dims.end());
            Hid sp(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
            Hid d(H5Dcreate2(f, ds.name.c_str(), H5T_IEEE_F64LE, sp, lcpl, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
            ok = ok && d.ok() && (ds.data.empty() || H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, ds.data.data()) >= 0);
        }
    }
    for (const auto& [k, v] : attributes) {
        Hid t(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(t, v.size() + 1);
        Hid sp(H5Screate(H5S_SCALAR), H5Sclose);
        Hid a(H5Acreate2(f, k.c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
        ok = ok && a.ok() && H5Awrite(a, t, v.c_str()) >= 0;
    }
    if (!ok) throw Error(fmt::format("{}: writing the HDF5 file failed", file));
    f.commit();
}

}  // namespace whirl::h5
