// The TM set's checks (see set.hpp).
#include "whirl/tm/set.hpp"

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include "whirl/error.hpp"

namespace whirl::tm {

void TransferMatrixSet::resize(std::size_t nv, std::size_t nfreq) {
    V.assign(nv, 0.0);
    freq.assign(nfreq, 0.0);
    H.assign(nv * nfreq * 36, std::complex<double>(0.0, 0.0));
}

void TransferMatrixSet::validate(const std::string& who) const {
    if (V.empty()) throw Error(fmt::format("{}: the speed list V is empty", who));
    if (freq.empty()) throw Error(fmt::format("{}: the frequency list freq is empty", who));
    for (std::size_t i = 0; i < V.size(); ++i) {
        if (!std::isfinite(V[i]) || V[i] < 0.0) throw Error(fmt::format("{}: V[{}] must be finite and >= 0 m/s (got {})", who, i, V[i]));
        if (i > 0 && !(V[i] > V[i - 1])) throw Error(fmt::format("{}: V must increase strictly (V[{}] = {} after {})", who, i, V[i], V[i - 1]));
    }
    for (std::size_t j = 0; j < freq.size(); ++j) {
        if (!std::isfinite(freq[j]) || freq[j] < 0.0)
            throw Error(fmt::format("{}: freq[{}] must be finite and >= 0 Hz (got {})", who, j, freq[j]));
        if (j > 0 && !(freq[j] > freq[j - 1]))
            throw Error(fmt::format("{}: freq must increase strictly (freq[{}] = {} after {})", who, j, freq[j], freq[j - 1]));
    }
    if (H.size() != V.size() * freq.size() * 36)
        throw Error(fmt::format("{}: H has {} entries, expected nV x nf x 6 x 6 = {}", who, H.size(), V.size() * freq.size() * 36));
    for (std::size_t k = 0; k < H.size(); ++k)
        if (!std::isfinite(H[k].real()) || !std::isfinite(H[k].imag())) {
            const std::size_t iv = k / (freq.size() * 36), jf = (k / 36) % freq.size();
            throw Error(fmt::format("{}: H at V[{}], freq[{}], entry ({}, {}) is not finite", who, iv, jf, (k / 6) % 6, k % 6));
        }
    members(*this, [&](const Member& m, const auto& v) {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::vector<double>>)
            if (m.store == Store::PerSpeed && !v.empty() && v.size() != V.size())
                throw Error(fmt::format("{}: {} has {} values, expected one per speed ({})", who, m.name, v.size(), V.size()));
    });
}

namespace {
// "a, b or c" of the choices "a|b|c"
std::string choiceText(const std::string& choices) {
    std::vector<std::string> c;
    for (std::size_t a = 0;;) {
        const std::size_t b = choices.find('|', a);
        c.push_back(choices.substr(a, b == std::string::npos ? std::string::npos : b - a));
        if (b == std::string::npos) break;
        a = b + 1;
    }
    std::string out;
    for (std::size_t i = 0; i < c.size(); ++i) out += (i == 0 ? "" : i + 1 == c.size() ? " or " : ", ") + c[i];
    return out;
}
bool isChoice(const std::string& v, const std::string& choices) {
    for (std::size_t a = 0;;) {
        const std::size_t b = choices.find('|', a);
        if (choices.compare(a, b == std::string::npos ? std::string::npos : b - a, v) == 0) return true;
        if (b == std::string::npos) return false;
        a = b + 1;
    }
}
}  // namespace

void TransferMatrixSet::validateAttributes(const std::string& who) const {
    members(*this, [&](const Member& m, const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if (m.store != Store::Attribute || m.rule == Rule::Any) return;
        constexpr bool number = std::is_same_v<T, double> || std::is_same_v<T, int>;
        if ((m.rule == Rule::Positive || m.rule == Rule::NonNegative) != number || (!number && !std::is_same_v<T, std::string>))
            throw std::logic_error(std::string("TransferMatrixSet::members: the rule of ") + m.name + " does not apply to its type");
        if constexpr (std::is_same_v<T, double>) {
            if (m.rule == Rule::Positive && (!std::isfinite(v) || !(v > 0.0)))
                throw Error(fmt::format("{}: attribute {} must be finite and > 0{} (got {})", who, m.name, m.unit, v));
            if (m.rule == Rule::NonNegative && (!std::isfinite(v) || v < 0.0))
                throw Error(fmt::format("{}: attribute {} must be finite and >= 0{} (got {})", who, m.name, m.unit, v));
        } else if constexpr (std::is_same_v<T, int>) {
            if ((m.rule == Rule::Positive && !(v > 0)) || (m.rule == Rule::NonNegative && v < 0))
                throw Error(fmt::format("{}: attribute {} must be {} 0 (got {})", who, m.name, m.rule == Rule::Positive ? ">" : ">=", v));
        } else if constexpr (std::is_same_v<T, std::string>) {
            if (m.rule == Rule::OneOf && !isChoice(v, m.choices))
                throw Error(fmt::format("{}: attribute {} must be {} (got '{}')", who, m.name, choiceText(m.choices), v));
            if (m.rule == Rule::NotEmpty && v.empty()) throw Error(fmt::format("{}: attribute {} must not be empty", who, m.name));
        }
    });
}

}  // namespace whirl::tm
