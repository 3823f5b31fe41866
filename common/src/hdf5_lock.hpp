// The HDF5 layer under Whirl's readers and writers (tm_file.cpp, hdf5_io.cpp; defined in hdf5_io.cpp):
// - one lock for every HDF5 call: Debian's libhdf5 is built without thread safety (H5is_library_threadsafe() is
//   false), and sweeps write point files from worker threads;
// - files are built in memory (core driver) and written by writeFileAtomic: a full disk is a plain write error,
//   never a failed H5Fclose that leaves the file open inside libhdf5 (whose exit handler then crashes);
// - files are read by libhdf5 only in a forked child process, from an image of their bytes, and the result comes
//   back packed through a pipe: a damaged file that makes libhdf5 itself overflow a buffer, use freed memory or
//   crash (in H5Aexists on a corrupted attribute message, found by fuzzing) takes down only the child, and the
//   reader reports a damaged file.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <hdf5.h>

namespace whirl::detail {
inline std::recursive_mutex& hdf5Mutex() {
    static std::recursive_mutex m;
    return m;
}

// RAII handle for HDF5 ids.
struct Hid {
    hid_t id = -1;
    herr_t (*close)(hid_t) = nullptr;
    Hid(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
    Hid(const Hid&) = delete;
    Hid& operator=(const Hid&) = delete;
    ~Hid() {
        if (id >= 0 && close) close(id);
    }
    operator hid_t() const { return id; }
    bool ok() const { return id >= 0; }
};

struct QuietHdf5 {  // HDF5 prints its own error stack otherwise
    H5E_auto2_t func = nullptr;
    void* data = nullptr;
    QuietHdf5() {
        H5Eget_auto2(H5E_DEFAULT, &func, &data);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

// An HDF5 file created in memory (core driver, no backing store) with the creation and access properties `fcpl`
// and `fapl` (H5P_DEFAULT or a list; copied). commit() flushes it, closes it (its result checked) and writes its
// bytes to `path` with writeFileAtomic; the destructor closes a file not committed. Throws whirl::Error naming `path`.
class MemoryFile {
public:
    MemoryFile(std::string path, hid_t fcpl, hid_t fapl);
    ~MemoryFile();
    MemoryFile(const MemoryFile&) = delete;
    MemoryFile& operator=(const MemoryFile&) = delete;
    hid_t id() const { return id_; }
    operator hid_t() const { return id_; }
    void commit();

private:
    std::string path_;
    hid_t id_ = -1;
};

// The bytes of the regular file `path` that HDF5 will read (`what`: "TM file", "HDF5 file"). Throws whirl::Error
// naming the file when it is not a regular file, cannot be read, or has no HDF5 signature.
std::string readHdf5Bytes(const std::string& path, const std::string& what);
// The HDF5 file held in `bytes`, opened read-only (core driver, file image); -1 when HDF5 cannot open it.
hid_t openImage(const std::string& bytes, const std::string& path);

// Runs `read` (a read of `path` with libhdf5) in a forked child process and returns the bytes it returned there
// (a packed result, see Packer); libhdf5 never parses the file in this process, so a damaged file that makes it
// crash or corrupt memory takes down only the child. Throws whirl::Error with the message of `read`'s exception,
// or naming `path` as damaged when the child died. Takes hdf5Mutex() for the fork only (the child's copy of
// libhdf5 is then idle); `read` must not take it (the child's copy of the lock belongs to another thread).
std::string readInChild(const std::function<std::string()>& read, const std::string& path);

// The bytes of a result passed from the child (readInChild): numbers, texts and lists of them, in order.
class Packer {
public:
    void u64(std::uint64_t v) { raw(&v, sizeof v); }
    void num(double v) { raw(&v, sizeof v); }
    void text(const std::string& s) {
        u64(s.size());
        out_ += s;
    }
    void nums(const std::vector<double>& v) {
        u64(v.size());
        if (!v.empty()) raw(v.data(), v.size() * sizeof(double));
    }
    const std::string& bytes() const { return out_; }

private:
    void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
    std::string out_;
};

// Reads what a Packer wrote, in the same order; throws whirl::Error naming `path` when the bytes end early.
class Unpacker {
public:
    Unpacker(const std::string& in, std::string path) : in_(in), path_(std::move(path)) {}
    std::uint64_t u64() {
        std::uint64_t v = 0;
        raw(&v, sizeof v);
        return v;
    }
    double num() {
        double v = 0;
        raw(&v, sizeof v);
        return v;
    }
    std::string text() {
        const std::uint64_t n = count(1);
        std::string s = in_.substr(pos_, n);
        pos_ += n;
        return s;
    }
    std::vector<double> nums() {
        std::vector<double> v(count(sizeof(double)));
        if (!v.empty()) raw(v.data(), v.size() * sizeof(double));
        return v;
    }
    bool done() const { return pos_ == in_.size(); }

private:
    std::uint64_t count(std::size_t item) {
        const std::uint64_t n = u64();
        if (n > (in_.size() - pos_) / item) fail();
        return n;
    }
    void raw(void* p, std::size_t n) {
        if (n > in_.size() - pos_) fail();
        std::memcpy(p, in_.data() + pos_, n);
        pos_ += n;
    }
    [[noreturn]] void fail() const;
    const std::string& in_;
    std::string path_;
    std::size_t pos_ = 0;
};

// Whether the dataset `d` can hold the `n` numbers its header declares: contiguous / compact data must have that
// many bytes in the file, chunked (compressed) data at most 1000 times its stored bytes. A damaged header must not
// make the reader, or HDF5's own buffers, allocate gigabytes for a small file. Returns "" or the reason.
inline std::string datasetSizeProblem(hid_t d, std::size_t n) {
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
}  // namespace whirl::detail
