#pragma once

#include <cstdint>

namespace glint {

/// splitmix64's finaliser: a strong 64-bit mix, used to turn (seed, x, y, sample) into a stream.
inline uint64_t mix64(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/// PCG32 (O'Neill 2014): small, fast and statistically sound. One is made per pixel sample,
/// seeded from the sample's coordinates, never from a thread, so images do not depend on
/// scheduling.
class Rng {
  public:
    Rng(uint64_t seed, uint32_t x, uint32_t y, uint32_t sample) {
        const uint64_t key = mix64(seed ^ mix64((uint64_t(x) << 32 | y) ^ mix64(sample)));
        inc_ = (mix64(key + 0x9e3779b97f4a7c15ULL) << 1) | 1;
        state_ = 0;
        next_u32();
        state_ += key;
        next_u32();
    }

    uint32_t next_u32() {
        const uint64_t old = state_;
        state_ = old * 6364136223846793005ULL + inc_;
        const uint32_t xorshifted = uint32_t(((old >> 18) ^ old) >> 27);
        const uint32_t rot = uint32_t(old >> 59);
        return (xorshifted >> rot) | (xorshifted << ((32 - rot) & 31));
    }

    /// Uniform in [0, 1): the top 24 bits, so 1.0f can never come out.
    float next_float() { return float(next_u32() >> 8) * 0x1p-24f; }

  private:
    uint64_t state_, inc_;
};

}  // namespace glint
