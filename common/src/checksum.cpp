#include "whirl/checksum.hpp"

#include <cstdint>

#include <fmt/format.h>

namespace whirl {

std::string hashText(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return fmt::format("{:016x}", h);
}

}  // namespace whirl
