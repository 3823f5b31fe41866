// Field tables of settings structs: one declaration of every field, from which keys are generated (the sweep's
// reuse key of a point, identify/tm_set.hpp), so that a setting cannot be left out of them by hand.
//
// A settings struct S declares, next to its fields,
//     template <class Self, class V> static void fields(Self& s, V&& v) {
//         v("name", s.name, fields::Role::Input);  ...  // every field, once, in declaration order
//     }
// (Self is S or const S). tests/test_settings_key.cpp counts each struct's fields independently of the table,
// so a field added to the struct but not to its table fails that test.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "whirl/checksum.hpp"
#include "whirl/error.hpp"

namespace whirl::fields {

// What a field is to a key.
enum class Role {
    Input,        // determines the result: in the key, spelled out
    InputHashed,  // determines the result, long (a whole model): in the key as the FNV-1a hash of its spelled-out text
    PerPoint,     // set per point by the computation itself (the speed, the trim's pitch): the key names the point's
                  // own value instead (ConfigSpec::pointInputs)
    Execution,    // how the work is run (thread counts): the results do not depend on it; not in the key
    Provenance,   // names, file paths, line numbers: recorded elsewhere, not in the key
};

// What a setting describes, OpenFAST's registry's split of a module's variables (parameters, inputs, states, each
// with its unit): the model simulated, the operating point it is simulated at, the numerics of the computation (the
// results depend on them within its accuracy) or its execution (how the work is run: the results do not).
enum class Group { Model, OperatingPoint, Numerics, Execution };
inline const char* toString(Group g) {
    return g == Group::Model ? "model" : g == Group::OperatingPoint ? "operating point" : g == Group::Numerics ? "numerics" : "execution";
}

// A field's whole declaration, for tables that state more than the role: its group, its unit (SI; "-": none), what it
// is, and the range of its valid values (bounds of arithmetic fields; none by default), so that the keys, the
// validation (checkRanges) and the descriptions come from this one declaration. It converts to its Role: every
// visitor of (name, member, Role) reads a table of Decls unchanged.
struct Decl {
    Role role = Role::Input;
    Group group = Group::Model;
    const char* unit = "-";
    const char* doc = "";
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    bool lo_open = false, hi_open = false;  // true: a strict inequality

    constexpr operator Role() const { return role; }
    constexpr Decl withDoc(const char* u, const char* text) const { Decl d = *this; d.unit = u; d.doc = text; return d; }
    constexpr Decl atLeast(double x) const { Decl d = *this; d.lo = x; d.lo_open = false; return d; }
    constexpr Decl greater(double x) const { Decl d = *this; d.lo = x; d.lo_open = true; return d; }
    constexpr Decl less(double x) const { Decl d = *this; d.hi = x; d.hi_open = true; return d; }
    bool hasRange() const { return lo > -std::numeric_limits<double>::infinity() || hi < std::numeric_limits<double>::infinity(); }
    bool admits(double x) const { return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi); }
    std::string rangeText() const {  // "> 0", ">= 0", "in (-1.4, 1.4)"
        if (!(hi < std::numeric_limits<double>::infinity())) return fmt::format("{} {:g}", lo_open ? ">" : ">=", lo);
        if (!(lo > -std::numeric_limits<double>::infinity())) return fmt::format("{} {:g}", hi_open ? "<" : "<=", hi);
        return fmt::format("in {}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
    }
};

namespace detail {
struct Probe {
    template <class X>
    void operator()(const char*, X&, Role) const {}
};
template <class T, class = void>
struct HasFields : std::false_type {};
template <class T>
struct HasFields<T, std::void_t<decltype(T::fields(std::declval<const T&>(), std::declval<const Probe&>()))>> : std::true_type {};
template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};
template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
}  // namespace detail

template <class T>
inline constexpr bool hasFields = detail::HasFields<T>::value;

// The canonical text of a struct's fields of role Input and InputHashed, "name value" joined by "; " (nested
// structs and containers by their paths: "sim.rho", "blade.stations[3].EA"): doubles to 17 significant digits
// (round-trip exact), enums by their toString (found by argument-dependent lookup).
class KeyWriter {
public:
    template <class T>
    void add(const std::string& name, const T& x, Role role = Role::Input) {
        if (role == Role::Input) {
            value(name, x);
        } else if (role == Role::InputHashed) {
            KeyWriter sub;
            sub.value(name, x);
            item(name, fmt::format("fnv1a {}", hashText(sub.text())));
        }
    }
    const std::string& text() const { return out_; }

private:
    void item(const std::string& name, const std::string& v) {
        if (!out_.empty()) out_ += "; ";
        out_ += name + " " + v;
    }
    template <class T>
    void value(const std::string& name, const T& x) {
        if constexpr (hasFields<T>) {
            T::fields(x, [&](const char* n, const auto& m, Role r) { add(name.empty() ? std::string(n) : name + "." + n, m, r); });
        } else if constexpr (std::is_same_v<T, bool>) {
            item(name, x ? "true" : "false");
        } else if constexpr (std::is_enum_v<T>) {
            item(name, toString(x));
        } else if constexpr (std::is_integral_v<T>) {
            item(name, fmt::format("{}", x));
        } else if constexpr (std::is_floating_point_v<T>) {
            item(name, fmt::format("{:.17g}", x));
        } else if constexpr (std::is_same_v<T, std::string>) {
            // strings may hold "; ": long or not, by length and hash, unambiguous
            item(name, x.size() <= 64 && x.find(';') == std::string::npos ? "'" + x + "'"
                                                                          : fmt::format("text of {} chars fnv1a {}", x.size(), hashText(x)));
        } else if constexpr (detail::IsOptional<T>::value) {
            if (x) value(name, *x);
            else item(name, "none");
        } else if constexpr (detail::IsVector<T>::value || detail::IsArray<T>::value) {
            item(name + ".size", fmt::format("{}", x.size()));
            for (std::size_t i = 0; i < x.size(); ++i) value(fmt::format("{}[{}]", name, i), x[i]);
        } else {
            static_assert(sizeof(T) == 0, "KeyWriter: a field type without a canonical text");
        }
    }
    std::string out_;
};

// The key text of a settings struct (its Input fields, recursively).
template <class T>
std::string keyText(const T& s) {
    KeyWriter w;
    w.add("", s);
    return w.text();
}

// Every arithmetic field of a table of Decls (not nested structs) inside its declared range; throws whirl::Error
// "WHAT: NAME (DOC, UNIT) must be RANGE (got X)" for the first that is not (NaN never is).
template <class T>
void checkRanges(const T& s, const std::string& what) {
    T::fields(s, [&](const char* name, const auto& x, const auto& d) {
        using X = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<std::decay_t<decltype(d)>, Decl> && std::is_arithmetic_v<X> && !std::is_same_v<X, bool>) {
            if (d.hasRange() && !d.admits(static_cast<double>(x)))
                throw Error(fmt::format("{}: {} ({}, {}) must be {} (got {:g})", what, name, d.doc, d.unit, d.rangeText(),
                                        static_cast<double>(x)));
        }
    });
}

}  // namespace whirl::fields
