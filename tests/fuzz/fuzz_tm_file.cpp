// libFuzzer target: TM files (HDF5, whirl/tm/file.hpp) through tm::readTmFile, and the
// generic dataset reader h5::readDataset (HDF5 matrices of modal model files) on the same bytes.
#include "fuzz_util.hpp"
#include "whirl/hdf5_io.hpp"
#include "whirl/tm/file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::filesystem::path file = whirl::fuzz::scratchDir() / "fuzz.h5";
    whirl::fuzz::writeBytes(file, data, size);
    whirl::fuzz::expectOnlyWhirlErrors([&] { (void)whirl::tm::readTmFile(file.string()); });
    for (const char* ds : {"V", "freq", "trim/thrust"})
        whirl::fuzz::expectOnlyWhirlErrors([&] { (void)whirl::h5::readDataset(file.string(), ds); });
    return 0;
}
