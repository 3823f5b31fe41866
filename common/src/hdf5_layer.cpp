// The HDF5 layer (see hdf5_layer.hpp).
#include "whirl/hdf5_layer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/io.hpp"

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

// Whether the dataset `d` can hold the `n` numbers its header declares: contiguous / compact data must have that
// many bytes in the file, chunked (compressed) data at most 1000 times its stored bytes. A damaged header must not
// make the reader, or HDF5's own buffers, allocate gigabytes for a small file. Returns "" or the reason.
std::string datasetSizeProblem(hid_t d, std::size_t n) {
    if (n == 0) return {};
    const hid_t type = H5Dget_type(d), dcpl = H5Dget_create_plist(d);
    const double declared = static_cast<double>(n) * static_cast<double>(type >= 0 ? H5Tget_size(type) : 8);
    const double stored = static_cast<double>(H5Dget_storage_size(d));
    const bool chunked = dcpl >= 0 && H5Pget_layout(dcpl) == H5D_CHUNKED;
    if (type >= 0) H5Tclose(type);
    if (dcpl >= 0) H5Pclose(dcpl);
    if (!chunked && stored < declared)
        return fmt::format("declares {} numbers ({:.0f} bytes) but the file holds {:.0f} bytes of it (truncated or corrupted file)", n,
                           declared, stored);
    if (chunked && declared > 1000.0 * stored + 1e6)
        return fmt::format("declares {} numbers in {:.0f} stored bytes (an implausible compression ratio: corrupted file)", n, stored);
    return {};
}
}  // namespace

MemoryFile::MemoryFile(std::string path, std::size_t longest_attribute) : path_(std::move(path)) {
    Hid fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose), access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fcpl.ok() || !access.ok() || H5Pset_fapl_core(access, 1 << 20, 0) < 0)
        throw Error(fmt::format("{}: cannot set up the HDF5 file in memory", path_));
    // attributes in dense storage (HDF5 1.8 format) when one is longer than a compact attribute may be (64 KiB): the
    // model texts Whirl embeds may be
    if (longest_attribute > 60000) {  // only then: other files keep the original (byte-identical) layout
        H5Pset_attr_phase_change(fcpl, 0, 0);
        H5Pset_obj_track_times(fcpl, 0);  // no times in the root group's header: byte-identical files
        H5Pset_libver_bounds(access, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
    }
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

ReadProblem readStringAttribute(hid_t loc, const char* name, std::string& out) {
    if (H5Aexists(loc, name) <= 0) return ReadProblem::Missing;
    Hid a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) return ReadProblem::CannotOpen;
    Hid type(H5Aget_type(a), H5Tclose);
    if (!type.ok() || H5Tget_class(type) != H5T_STRING) return ReadProblem::WrongType;
    if (H5Tis_variable_str(type) > 0) {  // as h5py writes a Python str
        Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mem, H5T_VARIABLE);
        char* p = nullptr;
        const bool ok = H5Aread(a, mem, &p) >= 0 && p;
        if (ok) out = p;
        if (p) H5free_memory(p);
        return ok ? ReadProblem::None : ReadProblem::Unreadable;
    }
    // fixed length: read the bytes with the file's own size AND padding (a null-terminated memory type of the same
    // size drops the last character of a null-padded string, as numpy/h5py write them), then strip the padding
    const std::size_t n = H5Tget_size(type);
    const H5T_str_t pad = H5Tget_strpad(type);
    std::string buf(n, '\0');
    Hid mem(H5Tcopy(type), H5Tclose);
    if (H5Aread(a, mem, buf.data()) < 0) return ReadProblem::Unreadable;
    if (pad == H5T_STR_SPACEPAD) {
        while (!buf.empty() && buf.back() == ' ') buf.pop_back();
    } else {
        const std::size_t z = buf.find('\0');
        if (z != std::string::npos) buf.resize(z);
    }
    out = std::move(buf);
    return ReadProblem::None;
}

ReadProblem readNumberAttribute(hid_t loc, const char* name, double& out) {
    if (H5Aexists(loc, name) <= 0) return ReadProblem::Missing;
    Hid a(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
    Hid space(H5Aget_space(a), H5Sclose);
    Hid type(H5Aget_type(a), H5Tclose);
    if (!a.ok()) return ReadProblem::CannotOpen;
    if (H5Sget_simple_extent_npoints(space) != 1 || H5Tget_class(type) != H5T_FLOAT) return ReadProblem::WrongType;
    double v = 0;
    if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) return ReadProblem::Unreadable;
    out = v;
    return ReadProblem::None;
}

bool writeStringAttribute(hid_t loc, const char* name, const std::string& v) {
    Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, v.size() + 1);
    H5Tset_strpad(type, H5T_STR_NULLTERM);
    Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    Hid a(H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Awrite(a, type, v.c_str()) >= 0;
}

bool writeNumberAttribute(hid_t loc, const char* name, double v) {
    Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    Hid a(H5Acreate2(loc, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    return a.ok() && H5Awrite(a, H5T_NATIVE_DOUBLE, &v) >= 0;
}

bool writeDataset(hid_t loc, const char* name, const std::vector<hsize_t>& dims, const double* data, hid_t lcpl, bool track_times) {
    Hid space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
    Hid dcpl(track_times ? -1 : H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    if (!track_times) H5Pset_obj_track_times(dcpl, 0);  // no creation times: same data, byte-identical files
    Hid d(H5Dcreate2(loc, name, H5T_IEEE_F64LE, space, lcpl, track_times ? H5P_DEFAULT : dcpl.id, H5P_DEFAULT), H5Dclose);
    std::size_t n = 1;
    for (hsize_t v : dims) n *= static_cast<std::size_t>(v);
    return d.ok() && (n == 0 || !data || H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0);
}

NumbersRead readNumbers(hid_t loc, const char* name, std::size_t max_numbers,
                        const std::function<void(const std::vector<hsize_t>&)>& checkShape) {
    NumbersRead out;
    if (!hasLink(loc, name)) {
        out.problem = ReadProblem::Missing;
        return out;
    }
    Hid d(H5Dopen2(loc, name, H5P_DEFAULT), H5Dclose);
    if (!d.ok()) {
        out.problem = ReadProblem::CannotOpen;
        return out;
    }
    Hid space(H5Dget_space(d), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    out.dims.assign(rank > 0 ? static_cast<std::size_t>(rank) : 0u, 0);
    if (rank > 0) H5Sget_simple_extent_dims(space, out.dims.data(), nullptr);
    checkShape(out.dims);
    // the shape comes from the file: a damaged or hostile header may announce far more numbers than it holds (a
    // dataset without storage reads as fill values), so check before allocating
    std::size_t n = 1;
    for (hsize_t v : out.dims)
        if (v > max_numbers || (n *= static_cast<std::size_t>(v)) > max_numbers) {
            out.problem = ReadProblem::TooLarge;
            return out;
        }
    if ((out.why = datasetSizeProblem(d, n)) != "") {
        out.problem = ReadProblem::Damaged;
        return out;
    }
    out.data.resize(n);
    if (n && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data.data()) < 0) {
        out.data.clear();
        out.problem = ReadProblem::Unreadable;
    }
    return out;
}

}  // namespace whirl::detail
