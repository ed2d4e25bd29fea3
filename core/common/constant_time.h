// Comparing secrets (the bridge's shared token, an approval record's MAC) without a timing
// side channel: the time taken does not depend on where, or whether, the strings differ.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>

namespace gengrasp {

inline bool constant_time_equal(const std::string& a, const std::string& b) {
  unsigned char diff = static_cast<unsigned char>(a.size() != b.size());
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

}  // namespace gengrasp
