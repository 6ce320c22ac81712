// The splitmix64 finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mixer, the one hash of
// the counter-based draws of the sea's phases and the sensors' noise (docs/sea.md,
// docs/sensors.md) and of the tests' own portable random sequences.
#pragma once

#include <cstdint>

namespace ahcsim {

// z => splitmix64's output for the state z: finalise(z + 0x9e3779b97f4a7c15).
inline std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace ahcsim
