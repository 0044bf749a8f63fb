#pragma once
// Mean and sample standard deviation of a set of runs' values: the "mean ± std" of every table
// and band across seeds.
#include <cmath>
#include <limits>
#include <span>

namespace voroswarm::batch {

struct MeanSpread {
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< NaN for no values
  double spread = std::numeric_limits<double>::quiet_NaN();  ///< sample std (n − 1); 0 for one value
};

inline MeanSpread mean_and_spread(std::span<const double> values) {
  MeanSpread out;
  if (values.empty()) return out;
  const auto n = static_cast<double>(values.size());
  double sum = 0.0, squares = 0.0;
  for (const double v : values) sum += v;
  out.mean = sum / n;
  for (const double v : values) squares += (v - out.mean) * (v - out.mean);
  out.spread = values.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
  return out;
}

}  // namespace voroswarm::batch
