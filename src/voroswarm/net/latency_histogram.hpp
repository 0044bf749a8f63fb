#pragma once
// Latencies of a run of any length in a fixed space: counts in log-spaced bins 1 % wide from 1 µs
// to 100 s, counts below and above, and the exact minimum and maximum. A quantile is the
// nearest-rank bin's geometric centre, clamped to [min, max] (the minimum below the bins, the
// maximum above): within half a per cent of the exact nearest-rank value inside the bins' range.
#include <array>
#include <cstdint>
#include <limits>

namespace voroswarm::net {

class LatencyHistogram {
 public:
  void add(double value_ms);

  std::uint64_t count() const { return count_; }
  double min_ms() const { return count_ ? min_ms_ : 0.0; }
  double max_ms() const { return count_ ? max_ms_ : 0.0; }
  double mean_ms() const { return count_ ? sum_ms_ / static_cast<double>(count_) : 0.0; }
  /// The q-quantile (0 <= q <= 1, nearest rank) to within half a per cent; 0 for no values.
  double quantile(double q) const;

  static constexpr double kLowestMs = 1e-3, kHighestMs = 1e5, kBinRatio = 1.01;
  static constexpr std::size_t kBins = 1852;  // ⌈ln(kHighestMs / kLowestMs) / ln kBinRatio⌉

 private:
  std::array<std::uint64_t, kBins> counts_{};
  std::uint64_t below_ = 0, above_ = 0, count_ = 0;
  double min_ms_ = std::numeric_limits<double>::infinity(), max_ms_ = -std::numeric_limits<double>::infinity();
  double sum_ms_ = 0.0;
};

}  // namespace voroswarm::net
