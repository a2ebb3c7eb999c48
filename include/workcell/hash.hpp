#pragma once

#include <cstdint>
#include <string_view>

namespace workcell {

/// FNV-1a's 64-bit offset basis and prime.
inline constexpr std::uint64_t kFnv1aBasis = 0xcbf29ce484222325ULL;
inline constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ULL;

/// 64-bit FNV-1a of some bytes: stable across platforms and runs, unlike std::hash. Pass the hash so far
/// as `h` to go on over more bytes.
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1aBasis) {
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * kFnv1aPrime;
  return h;
}

}  // namespace workcell
