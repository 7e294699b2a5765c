#pragma once
// Saturating unsigned arithmetic for sizes declared by input files: a product or sum
// that overflows is the type's maximum, which every later "more than the file holds"
// check then refuses (instead of wrapping to a small, plausible size).
#include <limits>
#include <type_traits>

namespace pfslam {

template <class T>
T saturatingMul(T a, T b) {
  static_assert(std::is_unsigned_v<T>);
  T r{};
  return __builtin_mul_overflow(a, b, &r) ? std::numeric_limits<T>::max() : r;
}

template <class T>
T saturatingAdd(T a, T b) {
  static_assert(std::is_unsigned_v<T>);
  T r{};
  return __builtin_add_overflow(a, b, &r) ? std::numeric_limits<T>::max() : r;
}

}  // namespace pfslam
