// Matrices of model files, one reader for all of them: a key given inline (a matrix key of the schema: its values
// in SI) or as KEY_file, a CSV file (one row per line, numbers separated by commas, semicolons, tabs or blanks, '#'
// comments) or FILE.h5:/dataset (an HDF5 dataset of rank 1 or 2), relative to the model file (resolvePath). Errors
// are InputErrors naming the model file, the line and the key, or the CSV file and its line.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "whirl/record.hpp"

namespace whirl::schema {

// A real matrix read from a model file, row-major.
struct Matrix {
    std::size_t rows = 0, cols = 0;
    std::vector<double> data;
    double operator()(std::size_t i, std::size_t j) const { return data[i * cols + j]; }
};

// The matrix file named by the String key `key` of `r` (CSV or FILE.h5:/dataset, relative to r's file). Its
// values are used as they are (no unit conversion).
Matrix readMatrixFile(const Record& r, const std::string& key);

// `key` inline or `key_file` (readMatrixFile): both given is an error, neither is one when `required` (an empty
// matrix otherwise); rows and cols (> 0) the shape it must have.
Matrix matrixInput(const Record& r, const std::string& key, bool required, int rows, int cols);

}  // namespace whirl::schema
