// The schema layer: every key of every model file is declared once, with its type, unit, default, allowed range and
// description (SHARPy-style). The declarations are here; a YAML map is read and validated against them by Record
// (record.hpp: converted to SI, unknown keys rejected, every error as
//   FILE:LINE: key 'a.b[2].c': rule broken (got ...)
// ), the YAML text is loaded by yaml_text.hpp, and the model-file reference in docs/ is generated from the same
// declarations (schema_doc.hpp, `whirl schema`).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace whirl::schema {

enum class Type { Real, Integer, Boolean, String, Choice, RealList, RealMatrix, Object, ObjectList };
const char* toString(Type t);

// Units of a key (Key::unit). Either one unit, the same in every file ("m", "kg m^2", "rad/s", "-"), or
// "U_SI (SI) | U_tmm" (or "U_SI (SI) | U_tmm (t-mm-s)"): the value follows the unit system of its file (a modal
// file's `units: SI | t-mm-s`), e.g. "m (SI) | mm". A key whose elements have different units lists one unit per part, e.g. the hub
// modes "m, rad (SI) | mm, rad"; Key::parts says which elements each part applies to.
// Unit texts are products of symbols (- m mm kg t s N Pa MPa rad deg Hz W) separated by blanks, each with
// an optional integer power (^2, ^-1), and at most one '/' before the denominator: "kg m^2", "N m/Pa".
enum class UnitParts {
    One,          // one unit for every element
    RowsOfThree,  // rows 0-2 part 0, rows 3-5 part 1, and so on every 6 rows ([x y z phi theta psi] per node)
    FirstColumn,  // column 0 part 0 (an ID), the other columns part 1
};
// Factor from `unit` to SI ("mm" -> 1e-3, "t mm^2" -> 1e-3, "N mm/MPa" -> 1e-9, "deg" -> pi/180, "-" -> 1).
// Throws std::logic_error for a text that is not a unit of the form above.
double unitToSi(const std::string& unit);
// The shortest text that reads back as the same double ({:g} would write 2 pi as 6.28319): defaults, ranges, values
// in messages.
std::string numberText(double v);

class Schema;

struct Key {
    std::string name;
    Type type = Type::Real;
    std::string unit;         // unit of the value in the file ("-" for none)
    double to_si = 1.0;       // factor from the file unit to SI (deg -> rad: pi/180)
    std::string description;
    bool required = false;
    std::optional<std::string> default_value;  // as written in the file (before SI conversion)
    std::optional<double> lo, hi;              // allowed range (file units)
    bool lo_open = false, hi_open = false;     // true: strict inequality
    std::vector<std::string> choices;          // Type::Choice
    int rows = 0, cols = 0;                    // RealList length (rows) / RealMatrix size; 0 = any
    const Schema* sub = nullptr;               // Object / ObjectList
    UnitParts parts = UnitParts::One;          // which elements each part of a multi-part unit applies to

    // fluent setters used by the declarations
    Key& req() { required = true; return *this; }
    Key& def(double v);
    Key& def(const std::string& v) { default_value = v; return *this; }
    Key& def(const char* v) { default_value = std::string(v); return *this; }
    Key& def(bool v) { default_value = v ? "true" : "false"; return *this; }
    Key& positive() { lo = 0.0; lo_open = true; return *this; }
    Key& nonNegative() { lo = 0.0; lo_open = false; return *this; }
    Key& greater(double v) { lo = v; lo_open = true; return *this; }
    Key& atLeast(double v) { lo = v; lo_open = false; return *this; }
    Key& less(double v) { hi = v; hi_open = true; return *this; }
    Key& atMost(double v) { hi = v; hi_open = false; return *this; }
    Key& size(int n) { rows = n; return *this; }
    Key& size(int r, int c) { rows = r; cols = c; return *this; }
    Key& si(double f) { to_si = f; return *this; }
    Key& unitParts(UnitParts p) { parts = p; return *this; }
    std::string rangeText() const;  // e.g. "> 0", "[0, 1)"

    // true when the unit reads "U_SI (SI) | U_tmm": the value is in the unit system of its file
    bool followsUnitSystem() const;
    // The unit of part `part` in a file of unit system `system` ("SI" | "t-mm-s"); a unit that does not follow
    // the unit system is the same in both.
    std::string unitIn(const std::string& system, std::size_t part = 0) const;
    std::size_t unitPartCount() const;
    // The part (see UnitParts) of element (row, col) of a list (row = index) or matrix.
    std::size_t unitPartOf(std::size_t row, std::size_t col) const;
    // Factor from the file's value of element (row, col) to SI in a file of unit system `system`.
    double toSiIn(const std::string& system, std::size_t row = 0, std::size_t col = 0) const;
};

class Schema {
public:
    Schema(std::string name, std::string description) : name_(std::move(name)), description_(std::move(description)) {}
    Key& real(const std::string& name, const std::string& unit, const std::string& description);
    Key& angle(const std::string& name, const std::string& description);  // degrees in the file, rad inside
    Key& integer(const std::string& name, const std::string& description);
    Key& boolean(const std::string& name, const std::string& description);
    Key& text(const std::string& name, const std::string& description);
    Key& choice(const std::string& name, std::vector<std::string> choices, const std::string& description);
    Key& reals(const std::string& name, const std::string& unit, const std::string& description);
    Key& matrix(const std::string& name, const std::string& unit, int rows, int cols, const std::string& description);
    Key& object(const std::string& name, const Schema& sub, const std::string& description);
    Key& objects(const std::string& name, const Schema& sub, const std::string& description);

    const std::string& name() const { return name_; }
    const std::string& description() const { return description_; }
    const std::vector<Key>& keys() const { return keys_; }
    const Key* find(const std::string& name) const;

private:
    Key& add(Key k);
    std::string name_, description_;
    std::vector<Key> keys_;
};

}  // namespace whirl::schema
