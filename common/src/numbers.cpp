#include "whirl/numbers.hpp"

#include <charconv>
#include <cmath>

namespace whirl {
namespace {
// the text without blanks around it and after an optional '+' (std::from_chars takes '-' only), "" when nothing follows it
std::string_view unsigned_part(std::string_view t) {
    while (!t.empty() && (t.front() == ' ' || t.front() == '\t')) t.remove_prefix(1);
    while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
    if (!t.empty() && t.front() == '+') {
        t.remove_prefix(1);
        if (t.empty() || t.front() == '-' || t.front() == '+') return {};
    }
    return t;
}
}  // namespace

bool parseReal(std::string_view text, double& v) {
    const std::string_view t = unsigned_part(text);
    if (t.empty()) return false;
    // general format: decimal only (hex needs chars_format::hex); "inf" and "nan" parse, and are refused below
    double x = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), x, std::chars_format::general);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(x)) return false;
    v = x;
    return true;
}

bool parseInteger(std::string_view text, long long& v) {
    const std::string_view t = unsigned_part(text);
    if (t.empty()) return false;
    long long x = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), x, 10);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) return false;
    v = x;
    return true;
}

}  // namespace whirl
