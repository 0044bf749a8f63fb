// The positions CSV reader on any text: a table of finite positions with distinct ids, or a
// ScenarioError; never another exception, a crash or UB.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include "fuzz/fuzz_input.hpp"
#include "voroswarm/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto agents = voroswarm::scenario::parse_positions_csv(std::string(reinterpret_cast<const char*>(data), size), "f.csv");
    std::set<std::int32_t> ids;
    for (const auto& a : agents) {
      if (!a.p_W.allFinite()) voroswarm::fuzz::broken("a position read is not finite");
      if (!ids.insert(a.id).second) voroswarm::fuzz::broken("an id read twice");
    }
  } catch (const voroswarm::scenario::ScenarioError&) {
  }
  return 0;
}
