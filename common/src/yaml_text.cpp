// YAML text of model files (see yaml_text.hpp).
#include "whirl/yaml_text.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "whirl/error.hpp"

namespace whirl::schema {

std::string readTextFile(const std::string& path) {
    // only regular files: a FIFO or a device would block or never end
    std::error_code ec;
    const auto st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st)) throw InputError(path, 0, "", "the file does not exist");
    if (!std::filesystem::is_regular_file(st))
        throw InputError(path, 0, "", "not a regular file (a folder, FIFO or device cannot be an input file)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(fmt::format("{}: cannot open file for reading", path));
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

namespace {
// first byte offset of invalid UTF-8 in `s`, or npos (overlong forms and surrogates count as invalid)
std::size_t invalidUtf8(const std::string& s) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    const std::size_t n = s.size();
    for (std::size_t i = 0; i < n;) {
        const unsigned c = p[i];
        std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        if (len == 0 || i + len > n) return i;
        unsigned cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
        for (std::size_t k = 1; k < len; ++k) {
            if ((p[i + k] >> 6) != 0x2) return i;
            cp = (cp << 6) | (p[i + k] & 0x3F);
        }
        if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
            (cp >= 0xD800 && cp <= 0xDFFF))
            return i;
        i += len;
    }
    return std::string::npos;
}
}  // namespace

namespace {
// Counts the documents of a YAML stream (at most two) without building them, so that a stream whose parser
// makes no progress (yaml-cpp 0.7 on a ',' that starts a document) cannot loop.
struct DocumentStarts : YAML::EventHandler {
    std::vector<YAML::Mark> starts;
    void OnDocumentStart(const YAML::Mark& m) override { starts.push_back(m); }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};
}  // namespace

YAML::Node loadYamlText(const std::string& text, const std::string& filename) {
    if (const std::size_t bad = invalidUtf8(text); bad != std::string::npos) {
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n'));
        throw InputError(filename, line, "", "the file is not valid UTF-8 text", fmt::format("byte offset {}", bad));
    }
    try {
        std::istringstream in(text);
        YAML::Parser parser(in);
        DocumentStarts h;
        for (int i = 0; i < 2 && parser.HandleNextDocument(h); ++i) {
        }
        if (h.starts.size() > 1) {
            const YAML::Mark& m = h.starts[1];
            const int line = m.line >= 0 ? m.line + 1 : 0;
            std::size_t p = m.pos >= 0 ? static_cast<std::size_t>(m.pos) : 0;
            while (p < text.size() && (text[p] == ' ' || text[p] == '\t')) ++p;
            if (p < text.size() && text[p] == ',')
                throw InputError(filename, line, "", "malformed YAML: ',' outside a flow collection ([ ] or { })");
            if (text.compare(p, 3, "---") == 0)
                throw InputError(filename, line, "", "a second YAML document ('---'): a model file holds exactly one");
            throw InputError(filename, line, "", "malformed YAML: text after the end of the document");
        }
        return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw InputError(filename, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML: " + e.msg);
    }
}

YAML::Node loadYamlFile(const std::string& path) { return loadYamlText(readTextFile(path), path); }

}  // namespace whirl::schema
