// The project's own seeded RNG (README.md, "Determinism"): PCG32 (O'Neill 2014, pcg32_random_r),
// because std:: distributions differ between library versions and outputs must not.
#pragma once
#include <cstdint>

namespace crackkit {

class Pcg32 {
 public:
  explicit Pcg32(uint64_t seed = 1, uint64_t stream = 0xda3e39cb94b95bdbULL) { reseed(seed, stream); }
  void reseed(uint64_t seed, uint64_t stream) {
    state_ = 0;
    inc_ = (stream << 1u) | 1u;
    next();
    state_ += seed;
    next();
  }
  uint32_t next() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + inc_;
    uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31));
  }
  // Uniform in [0, bound), unbiased (pcg32_boundedrand_r).
  uint32_t below(uint32_t bound) {
    if (bound == 0) return 0;
    uint32_t threshold = (-bound) % bound;
    for (;;) {
      uint32_t r = next();
      if (r >= threshold) return r % bound;
    }
  }
  // Uniform double in [0, 1) with 53 random bits.
  double uniform() {
    uint64_t a = next() >> 5, b = next() >> 6;
    return (static_cast<double>(a) * 67108864.0 + static_cast<double>(b)) * (1.0 / 9007199254740992.0);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  uint64_t state_ = 0, inc_ = 0;
};

}  // namespace crackkit
