// The scenario reader on any text, with --set overrides taken from lines "#set key=value".
// Properties: bad input is a ScenarioError (never another exception, a crash or UB); a scenario
// that reads writes a resolved file that reads back to the same bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "voroswarm/scenario/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  for (std::size_t at = text.find("#set "); at != std::string::npos; at = text.find("#set ", at + 1))
    overrides.push_back(text.substr(at + 5, text.find('\n', at) == std::string::npos ? std::string::npos : text.find('\n', at) - at - 5));
  using voroswarm::scenario::ScenarioError;
  std::string resolved;
  try {
    resolved = voroswarm::scenario::to_yaml(voroswarm::scenario::parse_scenario(text, "fuzz.yaml", overrides));
  } catch (const ScenarioError&) {
    return 0;
  }
  try {
    if (voroswarm::scenario::to_yaml(voroswarm::scenario::parse_scenario(resolved, "resolved.yaml")) != resolved)
      voroswarm::fuzz::broken("the resolved scenario does not read back to the same bytes");
  } catch (const ScenarioError&) {
    voroswarm::fuzz::broken("the resolved scenario does not read back");
  }
  return 0;
}
