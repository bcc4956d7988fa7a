// Test support: a linear congruential generator of numbers in [-1, 1], the same sequence on every
// platform and standard library (std::uniform_real_distribution is not specified bit for bit),
// for the scenes of the engine's tests.
#pragma once

#include <cstdint>

namespace bpm::testing {

struct Lcg {
  std::uint64_t s;
  double Next() {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(s >> 11) / static_cast<double>(1ull << 53) * 2.0 - 1.0;
  }
};

}  // namespace bpm::testing
