// The schema declarations (see schema.hpp): key types, units, keys and schemas.
#include "whirl/schema.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "whirl/conventions.hpp"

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

std::string numberText(double v) { return fmt::format("{}", v); }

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
    default_value = numberText(v);
    return *this;
}

std::string Key::rangeText() const {
    if (!lo && !hi) return "";
    if (lo && !hi) return fmt::format("{} {}", lo_open ? ">" : ">=", numberText(*lo));
    if (!lo && hi) return fmt::format("{} {}", hi_open ? "<" : "<=", numberText(*hi));
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", numberText(*lo), numberText(*hi), hi_open ? ")" : "]");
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

}  // namespace whirl::schema
