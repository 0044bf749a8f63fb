#include "apps/default_scenario.hpp"

namespace voroswarm::apps {

const std::string_view kDefaultScenarioYaml = R"(# Thesis 3.2.2: seven drones over a 50 x 50 m field, sensing range 50 m, uniform density.
domain:
  polygon: [[0, 0], [50, 0], [50, 50], [0, 50]]
sensing:
  range: 50.0
)";

// Seven drones bunched near the centre just after take-off.
const std::string_view kDefaultPositionsCsv = R"(id,x,y
0,25.0,25.0
1,27.1,25.4
2,24.2,27.3
3,22.6,24.1
4,25.9,22.4
5,28.3,27.9
6,23.4,21.2
)";

}  // namespace voroswarm::apps
