#include "voroswarm/net/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace voroswarm::net {
namespace {

const double kLogRatio = std::log(LatencyHistogram::kBinRatio);

}  // namespace

void LatencyHistogram::add(double value_ms) {
  if (!std::isfinite(value_ms)) return;
  const double position = std::log(value_ms / kLowestMs) / kLogRatio;
  if (!(value_ms >= kLowestMs)) {
    ++below_;
  } else if (position >= static_cast<double>(kBins)) {
    ++above_;
  } else {
    ++counts_[static_cast<std::size_t>(position)];
  }
  ++count_;
  min_ms_ = std::min(min_ms_, value_ms);
  max_ms_ = std::max(max_ms_, value_ms);
  sum_ms_ += value_ms;
}

double LatencyHistogram::quantile(double q) const {
  if (count_ == 0) return 0.0;
  const double rank = std::clamp(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)), 1.0,
                                 static_cast<double>(count_));
  std::uint64_t seen = below_;
  if (static_cast<double>(seen) >= rank) return min_ms_;
  std::size_t bin = 0;
  for (; bin < kBins; ++bin) {
    seen += counts_[bin];
    if (static_cast<double>(seen) >= rank) break;
  }
  if (bin == kBins) return max_ms_;
  const double centre = kLowestMs * std::exp((static_cast<double>(bin) + 0.5) * kLogRatio);
  return std::clamp(centre, min_ms_, max_ms_);
}

}  // namespace voroswarm::net
