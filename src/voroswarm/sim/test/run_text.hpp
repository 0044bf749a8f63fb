#pragma once
// Test helper: a run's metrics as text, every number to 17 significant digits, for comparing
// two runs byte for byte.
#include <sstream>
#include <string>
#include <vector>

#include "voroswarm/sim/run.hpp"

namespace voroswarm::sim::testing {

inline std::string metrics_text(const std::vector<MetricsSample>& metrics) {
  std::ostringstream out;
  out.precision(17);
  for (const MetricsSample& m : metrics)
    out << m.t_s << ',' << m.H << ',' << m.A << ',' << m.E.value_or(-1.0) << ',' << m.cvt_error_m << ',' << m.alive << '\n';
  return out.str();
}

}  // namespace voroswarm::sim::testing
