#pragma once

#include <cstdint>
#include <string_view>

namespace wmr {

/// FNV-1a, 64-bit: a fast hash that tells files, rows and sweeps apart (a check against
/// accidents such as an edited file or a mixed-up folder, not against an adversary).
inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ULL;

inline std::uint64_t fnv1a(std::uint64_t hash, std::string_view bytes) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

/// `bytes` as one field of a record: a separator after it tells "ab","c" from "a","bc".
inline std::uint64_t fnv1a_field(std::uint64_t hash, std::string_view bytes) {
  return fnv1a(hash, bytes) ^ 0xff;
}

}  // namespace wmr
