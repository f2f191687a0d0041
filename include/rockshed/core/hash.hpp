#pragma once
// The one hash of the program: 64-bit FNV-1a (Fowler, Noll and Vo; the published
// offset basis 14695981039346656037 and prime 1099511628211). Used where a value must
// be the same on every machine and in every run: the packing cache key, the DEM
// world's state hash, the Monte Carlo fingerprint. Not a cryptographic hash.
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace rockshed::core {

class Fnv1a {
  public:
    static constexpr std::uint64_t offset_basis = 14695981039346656037ull;
    static constexpr std::uint64_t prime = 1099511628211ull;
    /// The start value of the DEM's hashes (the packing cache key, the world's state
    /// hash): the published basis without its last digit, as they were first written.
    /// Kept so that existing cache files and recorded hashes stay valid.
    static constexpr std::uint64_t dem_basis = 1469598103934665603ull;

    Fnv1a() = default;
    explicit Fnv1a(std::uint64_t basis) : h_(basis) {}

    /// Mixes one byte: h = (h xor byte) * prime.
    void add_byte(unsigned char byte) {
        h_ ^= byte;
        h_ *= prime;
    }
    void add(std::string_view bytes) {
        for (char c : bytes)
            add_byte(static_cast<unsigned char>(c));
    }
    /// The 8 bytes of the IEEE-754 representation, least significant first (the same
    /// value on every machine, whatever its byte order).
    void add(double x) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &x, sizeof bits);
        for (int k = 0; k < 8; ++k)
            add_byte(static_cast<unsigned char>((bits >> (8 * k)) & 0xffu));
    }
    void add(const std::vector<double>& values) {
        for (double x : values)
            add(x);
    }
    std::uint64_t value() const { return h_; }

  private:
    std::uint64_t h_ = offset_basis;
};

/// FNV-1a of a byte string, from `basis`.
inline std::uint64_t fnv1a(std::string_view bytes, std::uint64_t basis = Fnv1a::offset_basis) {
    Fnv1a h(basis);
    h.add(bytes);
    return h.value();
}

} // namespace rockshed::core
