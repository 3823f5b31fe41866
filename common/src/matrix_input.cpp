// Matrices of model files (see matrix_input.hpp).
#include "whirl/matrix_input.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/hdf5_io.hpp"
#include "whirl/numbers.hpp"

namespace whirl::schema {

Matrix readMatrixFile(const Record& r, const std::string& key) {
    const std::string spec = r.text(key);
    const auto h5 = spec.find(".h5:");
    if (h5 != std::string::npos) {
        const std::string file = resolvePath(r.file(), spec.substr(0, h5 + 3)), ds = spec.substr(h5 + 4);
        h5::Dataset d;
        try {
            d = h5::readDataset(file, ds);
        } catch (const Error& e) {
            r.fail(key, e.what());
        }
        return Matrix{d.dims[0], d.dims[1], std::move(d.data)};
    }
    const std::string file = resolvePath(r.file(), spec);
    std::ifstream in(file);
    if (!in) r.fail(key, fmt::format("cannot open the file '{}'", file), spec);
    Matrix m;
    std::string line;
    int ln = 0;
    while (std::getline(in, line)) {
        ++ln;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        for (char& c : line)
            if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
        std::istringstream ss(line);
        std::vector<double> row;
        std::string tok;
        while (ss >> tok) {
            double v = 0;
            if (!parseReal(tok, v))  // the whole token (a NUL byte inside is not its end), decimal, finite
                throw InputError(file, ln, "", "expected a finite decimal number", "'" + tok + "'");
            row.push_back(v);
        }
        if (row.empty()) continue;
        if (m.rows > 0 && row.size() != m.cols)
            throw InputError(file, ln, "", fmt::format("expected {} numbers like the first row", m.cols), std::to_string(row.size()));
        m.cols = row.size();
        ++m.rows;
        m.data.insert(m.data.end(), row.begin(), row.end());
    }
    if (m.rows == 0) throw InputError(file, 0, "", "the file has no numbers");
    return m;
}

Matrix matrixInput(const Record& r, const std::string& key, bool required, int rows, int cols) {
    const std::string fkey = key + "_file";
    const bool inl = r.has(key), file = r.has(fkey);
    if (inl && file) r.fail(fkey, fmt::format("give either `{}` or `{}`, not both", key, fkey));
    if (!inl && !file) {
        if (required) r.fail(key, fmt::format("required key is missing (or give {})", fkey));
        return Matrix();
    }
    const std::string where = inl ? key : fkey;
    Matrix m;
    if (inl) {
        const auto v = r.matrix(key);
        for (std::size_t i = 1; i < v.size(); ++i)
            if (v[i].size() != v[0].size())
                r.failItem(key, i, fmt::format("all rows need {} numbers like the first", v[0].size()), std::to_string(v[i].size()));
        m.rows = v.size();
        m.cols = v.empty() ? 0 : v.front().size();
        for (const auto& row : v) m.data.insert(m.data.end(), row.begin(), row.end());
    } else {
        m = readMatrixFile(r, fkey);
    }
    if ((rows > 0 && m.rows != static_cast<std::size_t>(rows)) || (cols > 0 && m.cols != static_cast<std::size_t>(cols)))
        r.fail(where, fmt::format("must be {} x {}", rows > 0 ? std::to_string(rows) : std::string("any"),
                                  cols > 0 ? std::to_string(cols) : std::string("any")),
               fmt::format("{} x {}", m.rows, m.cols));
    return m;
}

}  // namespace whirl::schema
