// The one checksum of Whirl: FNV-1a (64 bit) over bytes, as 16 hex digits. It names model inputs in outputs
// (hashText of a model text), keys caches and sweeps, and protects the data of TM files and DLM caches
// (ChecksumBytes: the bytes of the numbers and texts a checksum covers, in order).
#pragma once

#include <cstddef>
#include <string>
#include <type_traits>

namespace whirl {

// FNV-1a 64-bit hash of a text, as 16 hex digits.
std::string hashText(const std::string& text);

// The bytes a checksum covers, collected in order and hashed with hashText. Numbers enter as stored in memory
// (native doubles and integers: little-endian on every Debian target, the byte order of the HDF5 files).
class ChecksumBytes {
public:
    void bytes(const void* p, std::size_t n) {
        if (n) bytes_.append(static_cast<const char*>(p), n);
    }
    // the bytes of one plain value (a double, an integer, an enum)
    template <class T>
    void value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>, "ChecksumBytes::value: a plain value");
        bytes(&v, sizeof v);
    }
    void num(double v) { value(v); }
    // a text with its length first (as a double): "ab" + "c" differs from "a" + "bc"
    void text(const std::string& s) {
        num(static_cast<double>(s.size()));
        bytes_ += s;
    }
    std::string hex() const { return hashText(bytes_); }

private:
    std::string bytes_;
};

}  // namespace whirl
