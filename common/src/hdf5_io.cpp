// Model inputs, caches and result tables in HDF5 (see hdf5_io.hpp), on the HDF5 layer of hdf5_layer.hpp.
#include "whirl/hdf5_io.hpp"

#include <algorithm>
#include <cstdint>
#include <mutex>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/hdf5_layer.hpp"

namespace whirl::h5 {
namespace {
using detail::Hid;
using detail::ReadProblem;
constexpr std::size_t kMaxNumbers = 100000000;  // 1e8 numbers (800 MB) per dataset, as the OP4 reader's limit

// fn(file id) on the HDF5 file `file`, in a child process (hdf5_layer.hpp): fn returns its result packed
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
        const detail::NumbersRead got = detail::readNumbers(f, name.c_str(), kMaxNumbers, [&](const std::vector<hsize_t>& dims) {
            if (dims.size() < 1 || dims.size() > 2)
                throw Error(fmt::format("{}: dataset '{}' must have rank 1 or 2 (got {})", file, name, dims.size()));
        });
        const std::size_t rows = got.dims.empty() ? 0 : static_cast<std::size_t>(got.dims[0]),
                          cols = got.dims.size() == 2 ? static_cast<std::size_t>(got.dims[1]) : 1u;
        switch (got.problem) {
            case ReadProblem::None: break;
            case ReadProblem::TooLarge:
                throw Error(fmt::format("{}: dataset '{}' is too large ({} x {} numbers, at most {})", file, name, rows, cols, kMaxNumbers));
            case ReadProblem::Damaged: throw Error(fmt::format("{}: dataset '{}' {}", file, name, got.why));
            case ReadProblem::Unreadable: throw Error(fmt::format("{}: dataset '{}' cannot be read as numbers", file, name));
            default: throw Error(fmt::format("{}: no dataset '{}'", file, name));
        }
        detail::Packer p;
        p.u64(rows);
        p.u64(cols);
        p.nums(got.data);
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
        std::string v;
        switch (detail::readStringAttribute(f, name.c_str(), v)) {
            case ReadProblem::None: return v;
            case ReadProblem::Missing:
            case ReadProblem::CannotOpen: throw Error(fmt::format("{}: no attribute '{}'", file, name));
            case ReadProblem::WrongType: throw Error(fmt::format("{}: attribute '{}' is not a string", file, name));
            default: throw Error(fmt::format("{}: attribute '{}' cannot be read", file, name));
        }
    });
}

void writeFile(const std::string& file, const std::vector<Dataset>& datasets,
               const std::vector<std::pair<std::string, std::string>>& attributes) {
    const std::lock_guard<std::recursive_mutex> hdf5_lock(detail::hdf5Mutex());  // libhdf5 is not thread-safe
    const detail::QuietHdf5 q;
    std::size_t longest = 0;
    for (const auto& kv : attributes) longest = std::max(longest, kv.second.size());
    detail::MemoryFile f(file, longest);
    bool ok = true;
    {
        Hid lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
        H5Pset_create_intermediate_group(lcpl, 1);
        for (const auto& ds : datasets) {
            const std::vector<hsize_t> dims(ds.dims.begin(), ds.dims.end());
            ok = ok && detail::writeDataset(f, ds.name.c_str(), dims, ds.data.empty() ? nullptr : ds.data.data(), lcpl, true);
        }
    }
    for (const auto& [k, v] : attributes) ok = ok && detail::writeStringAttribute(f, k.c_str(), v);
    if (!ok) throw Error(fmt::format("{}: writing the HDF5 file failed", file));
    f.commit();
}

}  // namespace whirl::h5
