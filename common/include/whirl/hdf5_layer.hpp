// The one HDF5 layer under Whirl's readers and writers (the TM file, tm/src/file.cpp; model inputs, caches and
// result tables, hdf5_io.cpp; defined in common/src/hdf5_layer.cpp). It includes <hdf5.h>: only libraries that
// read or write HDF5 themselves include it (they link HDF5, the CMake target whirl_hdf5_c).
// - one lock for every HDF5 call: Debian's libhdf5 is built without thread safety (H5is_library_threadsafe() is
//   false), and sweeps write point files from worker threads;
// - RAII handles (Hid) and quiet errors (QuietHdf5: no HDF5 error stack printed; the callers word the message);
// - files are built in memory (core driver) and written by writeFileAtomic (temp file + rename): a full disk is a
//   plain write error, never a failed H5Fclose that leaves the file open inside libhdf5 (whose exit handler then
//   crashes), and a reader never sees a half-written file;
// - files are read by libhdf5 only in a forked child process, from an image of their bytes, and the result comes
//   back packed through a pipe: a damaged file that makes libhdf5 itself overflow a buffer, use freed memory or
//   crash (in H5Aexists on a corrupted attribute message, found by fuzzing) takes down only the child, and the
//   reader reports a damaged file;
// - the one implementation of each attribute and dataset read and write (string attributes of any padding, the
//   size checks of a dataset before anything is allocated).
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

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

// An HDF5 file created in memory (core driver, no backing store). commit() flushes it, closes it (its result
// checked) and writes its bytes to `path` with writeFileAtomic; the destructor closes a file not committed. Throws
// whirl::Error naming `path`. `longest_attribute`: the length of the longest attribute the file will hold; above
// what a compact attribute may hold (64 KiB) the attributes are kept in dense storage (HDF5 1.8 format, no times in
// the root group's header); other files keep the original layout, byte for byte.
class MemoryFile {
public:
    MemoryFile(std::string path, std::size_t longest_attribute);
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

// ---- attributes and datasets ----
// What went wrong reading an attribute or a dataset; the callers word the message (a TM file, a model input).
enum class ReadProblem {
    None,
    Missing,     // no such attribute / link
    CannotOpen,  // it exists but HDF5 cannot open it
    WrongType,   // not a string / not one floating-point number
    TooLarge,    // a dataset of more numbers than the reader allows
    Damaged,     // a dataset whose storage cannot hold what its header declares (NumbersRead::why)
    Unreadable,  // the read itself failed
};

// The string attribute `name` of `loc`: fixed-length strings with any padding (null-terminated as Whirl writes
// them, null-padded as h5py/numpy write them, space-padded: the padding is removed) and variable-length strings.
ReadProblem readStringAttribute(hid_t loc, const char* name, std::string& out);
// The attribute `name` of `loc` holding one floating-point number.
ReadProblem readNumberAttribute(hid_t loc, const char* name, double& out);
// A scalar attribute: a null-terminated fixed-length string (its length + 1 bytes), an IEEE double. false on failure.
bool writeStringAttribute(hid_t loc, const char* name, const std::string& v);
bool writeNumberAttribute(hid_t loc, const char* name, double v);
// A dataset of IEEE doubles of shape `dims` (row-major `data`; null: the fill values); `lcpl` the link creation properties (H5P_DEFAULT,
// or one that creates the intermediate groups); !track_times: no times in its header (the same data give the same
// bytes). false on failure.
bool writeDataset(hid_t loc, const char* name, const std::vector<hsize_t>& dims, const double* data, hid_t lcpl, bool track_times);

// Whether `loc` has a link `name` (a dataset or group; false for a path through a missing group).
inline bool hasLink(hid_t loc, const char* name) { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }

// A dataset read as doubles: its shape, its numbers (row-major) or what went wrong.
struct NumbersRead {
    ReadProblem problem = ReadProblem::None;
    std::vector<hsize_t> dims;
    std::vector<double> data;
    std::string why;  // ReadProblem::Damaged: datasetSizeProblem's reason
};
// The dataset `name` of `loc` as doubles. `checkShape(dims)` sees the shape before anything is allocated and may throw
// (the caller's rule for the shape); then a dataset with a dimension or a total of more than `max_numbers` numbers is
// TooLarge, one whose storage cannot hold what its header declares Damaged.
NumbersRead readNumbers(hid_t loc, const char* name, std::size_t max_numbers,
                        const std::function<void(const std::vector<hsize_t>&)>& checkShape);

}  // namespace whirl::detail
