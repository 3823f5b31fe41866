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
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "whirl/checksum.hpp"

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

}  // namespace whirl::fields
