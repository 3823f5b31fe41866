#include "whirl/schema.hpp"
#include "whirl/numbers.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <vector>
#include <algorithm>
#include <filesystem>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "whirl/conventions.hpp"
#include "whirl/error.hpp"

namespace whirl::schema {

const char* toString(Type t) {
    switch (t) {
        case Type::Real: return "real";
        case Type::Integer: return "integer";
        case Type::Boolean: return "boolean";
        case Type::String: return "string";
        case Type::Choice: return "choice";
        case Type::RealList: return "list of reals";
        case Type::RealMatrix: return "matrix of reals";
        case Type::Object: return "map";
        case Type::ObjectList: return "list of maps";
    }
    return "?";
}

namespace {
// shortest text that reads back as the same double ({:g} would write 2 pi as 6.28319, and the default would be
// read back rounded)
std::string num(double v) { return fmt::format("{}", v); }

std::string scalarText(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return fmt::format("a list of {}", n.size());
    if (n.IsMap()) return "a map";
    if (n.IsNull()) return "nothing";
    return "?";
}
int lineOf(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

bool parseDouble(const YAML::Node& n, double& v) { return n.IsScalar() && parseReal(n.Scalar(), v); }
bool parseBool(const YAML::Node& n, bool& v) {
    if (!n.IsScalar()) return false;
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "yes") { v = true; return true; }
    if (s == "false" || s == "False" || s == "no") { v = false; return true; }
    return false;
}
}  // namespace

// ---- units ----
namespace {
struct Dimensioned {
    double factor = 1.0;      // to SI
    int dim[4] = {0, 0, 0, 0};  // exponents of mass, length, time, angle
    bool sameDimension(const Dimensioned& o) const {
        for (int i = 0; i < 4; ++i)
            if (dim[i] != o.dim[i]) return false;
        return true;
    }
};
[[noreturn]] void badUnit(const std::string& unit, const std::string& why) {
    throw std::logic_error("schema: unit '" + unit + "': " + why);
}
Dimensioned symbolOf(const std::string& sym, const std::string& unit) {
    struct S {
        const char* name;
        double f;
        int m, l, t, a;
    };
    static const S table[] = {{"1", 1, 0, 0, 0, 0},    {"m", 1, 0, 1, 0, 0},       {"mm", 1e-3, 0, 1, 0, 0},
                              {"kg", 1, 1, 0, 0, 0},   {"t", 1e3, 1, 0, 0, 0},     {"s", 1, 0, 0, 1, 0},
                              {"N", 1, 1, 1, -2, 0},   {"Pa", 1, 1, -1, -2, 0},    {"MPa", 1e6, 1, -1, -2, 0},
                              {"rad", 1, 0, 0, 0, 1},  {"deg", kDegToRad, 0, 0, 0, 1}, {"Hz", 1, 0, 0, -1, 0},
                              {"W", 1, 1, 2, -3, 0}};
    for (const S& e : table)
        if (sym == e.name) {
            Dimensioned d;
            d.factor = e.f;
            d.dim[0] = e.m;
            d.dim[1] = e.l;
            d.dim[2] = e.t;
            d.dim[3] = e.a;
            return d;
        }
    badUnit(unit, "unknown symbol '" + sym + "'");
}
// one unit (no parts): "-", or factors with powers and one '/'
Dimensioned parseUnit(const std::string& unit) {
    Dimensioned out;
    std::string u = unit;
    while (!u.empty() && u.front() == ' ') u.erase(u.begin());
    while (!u.empty() && u.back() == ' ') u.pop_back();
    if (u == "-") return out;
    if (u.empty()) badUnit(unit, "empty");
    int sign = 1;
    std::size_t i = 0;
    bool any = false;
    while (i < u.size()) {
        if (u[i] == ' ') {
            ++i;
            continue;
        }
        if (u[i] == '/') {
            if (sign < 0 || !any) badUnit(unit, "one '/' after the numerator");
            sign = -1;
            any = false;
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < u.size() && u[j] != ' ' && u[j] != '/' && u[j] != '^') ++j;
        const std::string sym = u.substr(i, j - i);
        int power = 1;
        if (j < u.size() && u[j] == '^') {
            std::size_t k = j + 1;
            if (k < u.size() && u[k] == '-') ++k;
            const std::size_t d0 = k;
            while (k < u.size() && u[k] >= '0' && u[k] <= '9') ++k;
            if (k == d0) badUnit(unit, "'^' needs an integer power");
            power = std::stoi(u.substr(j + 1, k - j - 1));
            j = k;
        }
        const Dimensioned d = symbolOf(sym, unit);
        out.factor *= std::pow(d.factor, sign * power);
        for (int c = 0; c < 4; ++c) out.dim[c] += sign * power * d.dim[c];
        any = true;
        i = j;
    }
    if (!any) badUnit(unit, "no symbol after '/'");
    return out;
}
constexpr const char* kSiMark = " (SI) | ";
std::vector<std::string> splitParts(const std::string& s) {
    std::vector<std::string> out;
    std::size_t a = 0;
    for (;;) {
        const std::size_t b = s.find(',', a);
        out.push_back(s.substr(a, b == std::string::npos ? std::string::npos : b - a));
        if (b == std::string::npos) return out;
        a = b + 1;
    }
}
// the unit text of one unit system: the whole text, or its SI / t-mm-s side
std::string sideOf(const std::string& unit, const std::string& system) {
    const std::size_t at = unit.find(kSiMark);
    if (at == std::string::npos) return unit;
    if (system == "SI") return unit.substr(0, at);
    if (system == "t-mm-s") {  // "U_tmm" or "U_tmm (t-mm-s)"
        std::string u = unit.substr(at + std::strlen(kSiMark));
        const std::string mark = " (t-mm-s)";
        if (u.size() > mark.size() && u.compare(u.size() - mark.size(), mark.size(), mark) == 0) u.resize(u.size() - mark.size());
        return u;
    }
    throw std::logic_error("schema: unit system must be SI or t-mm-s (got " + system + ")");
}
// Declaration rules of a unit that follows the unit system: both sides are units, with as many parts, the SI
// side in SI, each part of the same dimension on both sides. (That a key of several parts says which elements
// each applies to, Key::unitParts, is set after the declaration: the unit tests check it.)
void checkDeclaredUnit(const Key& k) {
    const bool marked = k.unit.find("(SI)") != std::string::npos;
    if (!marked) return;
    if (!k.followsUnitSystem()) badUnit(k.unit, "'(SI)' only as \"U_SI (SI) | U_t-mm-s\" (key " + k.name + ")");
    const auto si = splitParts(sideOf(k.unit, "SI")), tmm = splitParts(sideOf(k.unit, "t-mm-s"));
    if (si.size() != tmm.size()) badUnit(k.unit, "the SI and t-mm-s sides need as many parts (key " + k.name + ")");
    for (std::size_t p = 0; p < si.size(); ++p) {
        const Dimensioned a = parseUnit(si[p]), b = parseUnit(tmm[p]);
        if (a.factor != 1.0) badUnit(k.unit, "the SI side must be in SI units (key " + k.name + ")");
        if (!a.sameDimension(b)) badUnit(k.unit, "the SI and t-mm-s units differ in dimension (key " + k.name + ")");
    }
}
}  // namespace

double unitToSi(const std::string& unit) { return parseUnit(unit).factor; }

bool Key::followsUnitSystem() const { return unit.find(kSiMark) != std::string::npos; }

std::size_t Key::unitPartCount() const { return splitParts(sideOf(unit, "SI")).size(); }

std::string Key::unitIn(const std::string& system, std::size_t part) const {
    const auto parts = splitParts(sideOf(unit, system));
    if (part >= parts.size()) throw std::logic_error(fmt::format("schema: key {} has no unit part {}", name, part));
    std::string u = parts[part];
    while (!u.empty() && u.front() == ' ') u.erase(u.begin());
    return u;
}

std::size_t Key::unitPartOf(std::size_t row, std::size_t col) const {
    switch (parts) {
        case UnitParts::One: return 0;
        case UnitParts::RowsOfThree: return (row / 3) % 2;
        case UnitParts::FirstColumn: return col == 0 ? 0 : 1;
    }
    return 0;
}

double Key::toSiIn(const std::string& system, std::size_t row, std::size_t col) const {
    return unitToSi(unitIn(system, unitPartOf(row, col)));
}

Key& Key::def(double v) {
    default_value = num(v);
    return *this;
}

std::string Key::rangeText() const {
    if (!lo && !hi) return "";
    if (lo && !hi) return fmt::format("{} {}", lo_open ? ">" : ">=", num(*lo));
    if (!lo && hi) return fmt::format("{} {}", hi_open ? "<" : "<=", num(*hi));
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", num(*lo), num(*hi), hi_open ? ")" : "]");
}

Key& Schema::add(Key k) {
    checkDeclaredUnit(k);
    for (const auto& e : keys_)
        if (e.name == k.name) throw std::logic_error("schema " + name_ + ": key declared twice: " + k.name);
    keys_.push_back(std::move(k));
    return keys_.back();
}
Key& Schema::real(const std::string& n, const std::string& unit, const std::string& d) {
    Key k; k.name = n; k.type = Type::Real; k.unit = unit; k.description = d;
    return add(k);
}
Key& Schema::angle(const std::string& n, const std::string& d) { return real(n, "deg", d).si(kDegToRad); }
Key& Schema::integer(const std::string& n, const std::string& d) {
    Key k; k.name = n; k.type = Type::Integer; k.unit = "-"; k.description = d;
    return add(k);
}
Key& Schema::boolean(const std::string& n, const std::string& d) {
    Key k; k.name = n; k.type = Type::Boolean; k.unit = "-"; k.description = d;
    return add(k);
}
Key& Schema::text(const std::string& n, const std::string& d) {
    Key k; k.name = n; k.type = Type::String; k.unit = "-"; k.description = d;
    return add(k);
}
Key& Schema::choice(const std::string& n, std::vector<std::string> c, const std::string& d) {
    Key k; k.name = n; k.type = Type::Choice; k.unit = "-"; k.description = d; k.choices = std::move(c);
    return add(k);
}
Key& Schema::reals(const std::string& n, const std::string& unit, const std::string& d) {
    Key k; k.name = n; k.type = Type::RealList; k.unit = unit; k.description = d;
    return add(k);
}
Key& Schema::matrix(const std::string& n, const std::string& unit, int r, int c, const std::string& d) {
    Key k; k.name = n; k.type = Type::RealMatrix; k.unit = unit; k.description = d; k.rows = r; k.cols = c;
    return add(k);
}
Key& Schema::object(const std::string& n, const Schema& sub, const std::string& d) {
    Key k; k.name = n; k.type = Type::Object; k.unit = "-"; k.description = d; k.sub = &sub;
    return add(k);
}
Key& Schema::objects(const std::string& n, const Schema& sub, const std::string& d) {
    Key k; k.name = n; k.type = Type::ObjectList; k.unit = "-"; k.description = d; k.sub = &sub;
    return add(k);
}
const Key* Schema::find(const std::string& n) const {
    for (const auto& k : keys_)
        if (k.name == n) return &k;
    return nullptr;
}

// ------------------------------------------------------------------------------------------------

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

Record Record::parseFile(const std::string& path, const Schema& schema) {
    return parseText(readTextFile(path), path, schema);
}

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

Record Record::parseText(const std::string& text, const std::string& filename, const Schema& schema) {
    const YAML::Node root = loadYamlText(text, filename);
    if (!root.IsMap()) throw InputError(filename, 1, "", "the file must be a YAML map of keys", scalarText(root));
    auto doc = std::make_shared<Doc>(Doc{filename, text});
    Record r(doc, &schema, root, "", 1);
    r.validate();
    return r;
}

Record::Record(std::shared_ptr<const Doc> doc, const Schema* schema, YAML::Node node, std::string path, int line)
    : doc_(std::move(doc)), schema_(schema), node_(std::move(node)), path_(std::move(path)), line_(line) {}

std::string Record::path(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
}

void Record::fail(const std::string& key, const std::string& rule, const std::string& got) const {
    throw InputError(doc_->file, line(key), path(key), rule, got);
}

int Record::line(const std::string& key) const {
    if (key.empty() || !node_.IsMap()) return line_;
    const YAML::Node& cn = node_;
    for (auto it = cn.begin(); it != cn.end(); ++it)
        if (it->first.Scalar() == key) return lineOf(it->second) ? lineOf(it->second) : lineOf(it->first);
    return line_;
}

int Record::lineOfItem(const std::string& key, std::size_t i) const {
    const YAML::Node v = valueOf(key);
    if (v.IsSequence() && i < v.size()) {
        const int l = lineOf(v[i]);
        if (l > 0) return l;
    }
    return line(key);
}

void Record::failItem(const std::string& key, std::size_t i, const std::string& rule, const std::string& got) const {
    throw InputError(doc_->file, lineOfItem(key, i), fmt::format("{}[{}]", path(key), i), rule, got);
}

const Key& Record::keyOf(const std::string& key) const {
    const Key* k = schema_->find(key);
    if (!k) throw std::logic_error("schema " + schema_->name() + " has no key " + key);
    return *k;
}

YAML::Node Record::valueOf(const std::string& key) const {
    if (!node_.IsMap()) return YAML::Node();
    const YAML::Node& cn = node_;
    for (auto it = cn.begin(); it != cn.end(); ++it)
        if (it->first.Scalar() == key) return it->second;
    return YAML::Node();
}

bool Record::has(const std::string& key) const {
    keyOf(key);
    YAML::Node v = valueOf(key);
    return v.IsDefined() && !v.IsNull();
}

namespace {
void checkRange(const Record& r, const Key& k, double v, const std::string& where) {
    bool bad = (k.lo && (k.lo_open ? !(v > *k.lo) : !(v >= *k.lo))) || (k.hi && (k.hi_open ? !(v < *k.hi) : !(v <= *k.hi)));
    if (bad) r.fail(where, "must be " + k.rangeText(), num(v));
}
}  // namespace

void Record::validate() const {
    if (!node_.IsMap()) throw InputError(doc_->file, line_, path_, "must be a map of keys", scalarText(node_));
    const YAML::Node& cn = node_;
    std::set<std::string> seen;
    for (auto it = cn.begin(); it != cn.end(); ++it) {
        std::string name = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
        int ln = lineOf(it->first);
        const Key* k = schema_->find(name);
        if (!k) {
            std::string allowed;
            for (const auto& kk : schema_->keys()) allowed += (allowed.empty() ? "" : ", ") + kk.name;
            throw InputError(doc_->file, ln, path(name), "unknown key (allowed here: " + allowed + ")");
        }
        if (!seen.insert(name).second) throw InputError(doc_->file, ln, path(name), "key given twice");
        // a copy (a cheap handle): yaml-cpp's iterator-> returns a proxy, a reference would dangle (ASan, issue 13)
        const YAML::Node v = it->second;
        if (v.IsNull())  // `key:` (or ~, null) would silently mean the default: say so instead
            throw InputError(doc_->file, ln, path(name),
                             k->required ? "required key has no value"
                                         : "the key has no value: give one, or leave the key out for its default" +
                                               (k->default_value ? " (" + *k->default_value + ")" : std::string()));
        const int vl = lineOf(v) ? lineOf(v) : ln;
        auto bad = [&](const std::string& rule) { throw InputError(doc_->file, vl, path(name), rule, scalarText(v)); };
        switch (k->type) {
            case Type::Real: {
                double d;
                if (!parseDouble(v, d)) bad("expected a finite number");
                checkRange(*this, *k, d, name);
                break;
            }
            case Type::Integer: {
                double d;
                // Record::integer converts to int: a larger magnitude would be undefined behaviour (issue 13)
                if (!parseDouble(v, d) || d != std::floor(d) || std::abs(d) > 2147483647.0)
                    bad("expected an integer (at most 2147483647 in magnitude)");
                checkRange(*this, *k, d, name);
                break;
            }
            case Type::Boolean: {
                bool b;
                if (!parseBool(v, b)) bad("expected true or false");
                break;
            }
            case Type::String:
                if (!v.IsScalar()) bad("expected a string");
                break;
            case Type::Choice: {
                if (!v.IsScalar()) bad("expected one of the allowed words");
                bool ok = false;
                std::string opts;
                for (const auto& c : k->choices) {
                    ok = ok || c == v.Scalar();
                    opts += (opts.empty() ? "" : "|") + c;
                }
                if (!ok) bad("must be one of " + opts);
                break;
            }
            case Type::RealList: {
                if (!v.IsSequence()) bad("expected a list of numbers");
                if (k->rows > 0 && static_cast<int>(v.size()) != k->rows) bad(fmt::format("expected {} numbers", k->rows));
                if (v.size() == 0) bad("expected a non-empty list of numbers");
                for (std::size_t i = 0; i < v.size(); ++i) {
                    double d;
                    if (!parseDouble(v[i], d))
                        throw InputError(doc_->file, lineOf(v[i]), fmt::format("{}[{}]", path(name), i), "expected a finite number", scalarText(v[i]));
                    checkRange(*this, *k, d, name);
                }
                break;
            }
            case Type::RealMatrix: {
                if (!v.IsSequence() || (k->rows > 0 && static_cast<int>(v.size()) != k->rows))
                    bad(fmt::format("expected a list of {} rows", k->rows));
                for (std::size_t i = 0; i < v.size(); ++i) {
                    const YAML::Node row = v[i];
                    if (!row.IsSequence() || (k->cols > 0 && static_cast<int>(row.size()) != k->cols))
                        throw InputError(doc_->file, lineOf(row), fmt::format("{}[{}]", path(name), i),
                                         fmt::format("expected a row of {} numbers", k->cols), scalarText(row));
                    for (std::size_t j = 0; j < row.size(); ++j) {
                        double d;
                        if (!parseDouble(row[j], d))
                            throw InputError(doc_->file, lineOf(row[j]), fmt::format("{}[{}][{}]", path(name), i, j),
                                             "expected a finite number", scalarText(row[j]));
                    }
                }
                break;
            }
            case Type::Object:
                Record(doc_, k->sub, v, path(name), vl).validate();
                break;
            case Type::ObjectList: {
                if (!v.IsSequence() || v.size() == 0) bad("expected a non-empty list of maps");
                for (std::size_t i = 0; i < v.size(); ++i)
                    Record(doc_, k->sub, v[i], fmt::format("{}[{}]", path(name), i), lineOf(v[i])).validate();
                break;
            }
        }
    }
    for (const auto& k : schema_->keys())
        if (k.required && !seen.count(k.name)) throw InputError(doc_->file, line_, path(k.name), "required key is missing");
}

double Record::real(const std::string& key) const {
    const Key& k = keyOf(key);
    YAML::Node v = valueOf(key);
    double d;
    if (v.IsDefined() && !v.IsNull()) {
        parseDouble(v, d);
    } else if (k.default_value) {
        d = std::strtod(k.default_value->c_str(), nullptr);
    } else {
        fail(key, "required key is missing");
    }
    return d * k.to_si;
}

int Record::integer(const std::string& key) const {
    const Key& k = keyOf(key);
    YAML::Node v = valueOf(key);
    double d = 0;
    if (v.IsDefined() && !v.IsNull()) parseDouble(v, d);
    else if (k.default_value) d = std::strtod(k.default_value->c_str(), nullptr);
    else fail(key, "required key is missing");
    return static_cast<int>(d);
}

bool Record::boolean(const std::string& key) const {
    const Key& k = keyOf(key);
    YAML::Node v = valueOf(key);
    bool b = false;
    if (v.IsDefined() && !v.IsNull()) parseBool(v, b);
    else if (k.default_value) b = *k.default_value == "true";
    else fail(key, "required key is missing");
    return b;
}

std::string Record::text(const std::string& key) const {
    const Key& k = keyOf(key);
    YAML::Node v = valueOf(key);
    if (v.IsDefined() && !v.IsNull()) return v.Scalar();
    if (k.default_value) return *k.default_value;
    fail(key, "required key is missing");
}

std::vector<double> Record::reals(const std::string& key) const {
    const Key& k = keyOf(key);
    YAML::Node v = valueOf(key);
    std::vector<double> out;
    if (!v.IsDefined() || v.IsNull()) {
        if (k.required) fail(key, "required key is missing");
        return out;
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
        double d;
        parseDouble(v[i], d);
        out.push_back(d * k.to_si);
    }
    return out;
}

std::vector<std::vector<double>> Record::matrix(const std::string& key) const {
    const Key& k = keyOf(key);
    YAML::Node v = valueOf(key);
    std::vector<std::vector<double>> out;
    if (!v.IsDefined() || v.IsNull()) {
        if (k.required) fail(key, "required key is missing");
        return out;
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
        std::vector<double> row;
        for (std::size_t j = 0; j < v[i].size(); ++j) {
            double d;
            parseDouble(v[i][j], d);
            row.push_back(d * k.to_si);
        }
        out.push_back(row);
    }
    return out;
}

Record Record::object(const std::string& key) const {
    const Key& k = keyOf(key);
    YAML::Node v = valueOf(key);
    if (!v.IsDefined() || v.IsNull()) {
        if (k.required) fail(key, "required key is missing");
        return Record(doc_, k.sub, YAML::Node(YAML::NodeType::Map), path(key), line_);
    }
    return Record(doc_, k.sub, v, path(key), lineOf(v));
}

std::vector<Record> Record::objects(const std::string& key) const {
    const Key& k = keyOf(key);
    YAML::Node v = valueOf(key);
    std::vector<Record> out;
    if (!v.IsDefined() || v.IsNull()) {
        if (k.required) fail(key, "required key is missing");
        return out;
    }
    for (std::size_t i = 0; i < v.size(); ++i)
        out.push_back(Record(doc_, k.sub, v[i], fmt::format("{}[{}]", path(key), i), lineOf(v[i])));
    return out;
}

// ------------------------------------------------------------------------------------------------

namespace {
// All schemas reachable from the roots, depth-first in declaration order, each once.
std::vector<const Schema*> schemaOrder(const std::vector<const Schema*>& roots) {
    std::vector<const Schema*> order;
    std::set<const Schema*> done;
    std::function<void(const Schema*)> visit = [&](const Schema* s) {
        if (!done.insert(s).second) return;
        order.push_back(s);
        for (const auto& k : s->keys())
            if (k.sub) visit(k.sub);
    };
    for (const auto* r : roots) visit(r);
    return order;
}
std::string typeText(const Key& k) {
    std::string type = toString(k.type);
    if (k.type == Type::Object || k.type == Type::ObjectList) type += " of `" + k.sub->name() + "`";
    if (k.type == Type::RealMatrix && k.rows > 0) type += fmt::format(" {}x{}", k.rows, k.cols);
    if (k.type == Type::RealList && k.rows > 0) type += fmt::format(" ({})", k.rows);
    return type;
}
std::string allowedText(const Key& k, const char* sep) {
    std::string allowed = k.rangeText();
    if (k.type == Type::Choice)
        for (const auto& c : k.choices) allowed += (allowed.empty() ? "" : sep) + ("`" + c + "`");
    return allowed;
}
std::string defaultText(const Key& k) {
    return k.required ? "**required**" : (k.default_value ? "`" + *k.default_value + "`" : "—");
}
}  // namespace

std::string toText(const std::vector<const Schema*>& roots) {
    std::string out;
    for (const auto* s : schemaOrder(roots)) {
        out += s->name() + ": " + s->description() + "\n";
        for (const auto& k : s->keys())
            out += fmt::format("  {:<20} {:<26} [{}] default {} {} - {}\n", k.name, typeText(k), k.unit, defaultText(k),
                               allowedText(k, "|"), k.description);
        out += "\n";
    }
    return out;
}

std::string toMarkdown(const std::vector<const Schema*>& roots, const std::string& title) {
    const std::vector<const Schema*> order = schemaOrder(roots);

    std::string md = "# " + title + "\n\n";
    md += "Generated by `whirl schema --markdown` from the declarations in the source; do not edit by hand.\n";
    md += "A test checks that this file and the declarations agree. Units are those of the value in the file;\n";
    md += "Whirl converts to SI (angles in degrees become radians). Unknown keys are errors.\n\n";
    for (const auto* s : order) {
        md += "## `" + s->name() + "`\n\n" + s->description() + "\n\n";
        md += "| key | type | unit | default | allowed | description |\n|---|---|---|---|---|---|\n";
        auto cell = [](std::string t) {  // a '|' inside a cell (e.g. "m (SI) | mm") would split the table row
            for (std::size_t i = t.find('|'); i != std::string::npos; i = t.find('|', i + 2)) t.replace(i, 1, "\\|");
            return t;
        };
        for (const auto& k : s->keys())
            md += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.name, typeText(k), cell(k.unit), defaultText(k),
                              allowedText(k, " \\| "), cell(k.description));
        md += "\n";
    }
    return md;
}

}  // namespace whirl::schema
