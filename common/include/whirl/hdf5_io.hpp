// HDF5 files of model inputs, caches and result tables (the TM file format: whirl/tm/file.hpp), on the HDF5
// layer of whirl/hdf5_layer.hpp; this header does not include <hdf5.h>.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace whirl::h5 {

struct Dataset {
    std::string name;               // path inside the file, e.g. "mode_1/g"
    std::vector<std::size_t> dims;  // shape
    std::vector<double> data;       // row-major
};

// Read one real dataset of rank 1 or 2 (rows x cols; rank 1 gives cols = 1). Throws whirl::Error
// "FILE: ..." when the file or the dataset cannot be read.
Dataset readDataset(const std::string& file, const std::string& name);

// A string attribute of the root group: fixed-length strings with any padding (null-terminated as Whirl
// writes them, null-padded as h5py/numpy write them, space-padded: the padding is removed) and
// variable-length strings. Throws whirl::Error naming the file and the attribute.
std::string readStringAttribute(const std::string& file, const std::string& name);

// Write datasets (groups created as needed) and string attributes on the root group, atomically
// (temp file + rename). Throws whirl::Error naming the file.
void writeFile(const std::string& file, const std::vector<Dataset>& datasets,
               const std::vector<std::pair<std::string, std::string>>& attributes);

}  // namespace whirl::h5
