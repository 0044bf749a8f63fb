#pragma once
// Scenario files (YAML). This part reads what every command needs, the coverage problem itself:
//   domain:  {polygon: [[x, y], ...]}
//   density: {uniform: w0, gaussians: [{mean: [x, y], sigma: s | covariance: [[a, b], [b, c]], weight: w}]}
//   sensing: {range: r}            # omitted or .inf: unlimited
// Errors name the file, line, key and what was expected (ScenarioError).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "voroswarm/density/density.hpp"
#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"

namespace voroswarm {

/// A bad scenario or input file; what() reads "file:line: key: what was expected, got what".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CoverageScenario {
  ConvexPolygon domain;
  Density density;
  double range_m = kUnlimitedRange;  ///< sensing range r [m]
};

/// Parses YAML text; source_name is used in error messages.
CoverageScenario parse_coverage_scenario(std::string_view yaml_text, const std::string& source_name);
CoverageScenario load_coverage_scenario(const std::string& path);

struct AgentPosition {
  std::int32_t id = 0;
  Vec2 p_W = Vec2::Zero();  ///< [m]
};

/// Reads a CSV with header `id,x,y`; ids must be unique non-negative integers.
std::vector<AgentPosition> read_positions_csv(const std::string& path);
std::vector<AgentPosition> parse_positions_csv(std::string_view text, const std::string& source_name);

}  // namespace voroswarm
