// Records: YAML maps validated against their schema (see record.hpp).
#include "whirl/record.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/numbers.hpp"
#include "whirl/yaml_text.hpp"

namespace whirl::schema {

namespace {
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

Record Record::parseFile(const std::string& path, const Schema& schema) {
    return parseText(readTextFile(path), path, schema);
}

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
    if (bad) r.fail(where, "must be " + k.rangeText(), numberText(v));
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

std::string Record::filePath(const std::string& key) const { return resolvePath(file(), text(key)); }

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

std::string resolvePath(const std::string& including_file, const std::string& path) {
    const std::filesystem::path q(path);
    if (q.is_absolute()) return path;
    return (std::filesystem::path(including_file).parent_path() / q).lexically_normal().string();
}

}  // namespace whirl::schema
