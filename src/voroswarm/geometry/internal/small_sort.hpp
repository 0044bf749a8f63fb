#pragma once
// Sorting the few candidate neighbours of one cell (typically 4–16) with Batcher's odd–even merge
// network: a fixed sequence of branch-free compare-exchanges, where insertion sort mispredicts a
// branch per element on these random keys. Longer lists fall back to std::sort.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <utility>

namespace voroswarm::internal {

namespace detail {

// Comparators of Batcher's network on N = 2^k inputs (Knuth, TAOCP 5.3.4, algorithm M).
template <int N>
constexpr auto batcher_network() {
  std::array<std::pair<int, int>, N * N> pairs{};
  int count = 0;
  for (int p = 1; p < N; p *= 2)
    for (int k = p; k >= 1; k /= 2)
      for (int j = k % p; j + k < N; j += 2 * k)
        for (int i = 0; i < std::min(k, N - j - k); ++i)
          if ((i + j) / (2 * p) == (i + j + k) / (2 * p)) pairs[count++] = {i + j, i + j + k};
  return std::pair{pairs, count};
}

template <int N>
void sort_padded(std::span<std::uint64_t> keys) {
  static constexpr auto kNetwork = batcher_network<N>();
  std::array<std::uint64_t, N> padded;
  std::copy(keys.begin(), keys.end(), padded.begin());
  std::fill(padded.begin() + static_cast<std::ptrdiff_t>(keys.size()), padded.end(), ~std::uint64_t{0});
#pragma GCC unroll 64
  for (int c = 0; c < kNetwork.second; ++c) {
    std::uint64_t& a = padded[kNetwork.first[c].first];
    std::uint64_t& b = padded[kNetwork.first[c].second];
    const std::uint64_t low = a < b ? a : b, high = a < b ? b : a;
    a = low;
    b = high;
  }
  std::copy_n(padded.begin(), keys.size(), keys.begin());
}

}  // namespace detail

/// Sorts keys ascending.
inline void sort_small(std::span<std::uint64_t> keys) {
  if (keys.size() <= 1) return;
  if (keys.size() <= 4) return detail::sort_padded<4>(keys);
  if (keys.size() <= 8) return detail::sort_padded<8>(keys);
  if (keys.size() <= 16) return detail::sort_padded<16>(keys);
  std::sort(keys.begin(), keys.end());
}

}  // namespace voroswarm::internal
