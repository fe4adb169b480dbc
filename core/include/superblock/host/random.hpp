// The seed derivations shared by the engine and the sweep layer. Documented in docs/sweeps.md:
// changing either function changes every random stream of every run.
#pragma once

#include <cstdint>
#include <string_view>

namespace superblock {

// SplitMix64's output function (Steele, Lea, Flood 2014) applied to state x: x + golden gamma,
// then the two xor-shift-multiply rounds.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// FNV-1a, 64 bit, of the bytes of s.
constexpr std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 14695981039346656037ull;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace superblock
