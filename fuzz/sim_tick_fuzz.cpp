// A few simulation steps of fuzzed scenarios (team size, domain, range, radio, noise, gains,
// vehicle model). Properties: a scenario either is refused with a ScenarioError or runs, and
// every live agent's true position stays finite.
#include <cstdint>
#include <string>

#include "fuzz/fuzz_input.hpp"
#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/sim/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using voroswarm::format_number;
  voroswarm::fuzz::Input in(data, size);
  const bool quadrotor = in.byte() % 4 == 0;
  const double side = in.decade(-2, 4);
  std::string yaml = "duration: 0.2\ndomain: {square: " + format_number(side) + "}\n";
  yaml += "sensing: {range: " + (in.byte() % 3 ? format_number(in.decade(-3, 1) * side) : std::string(".inf")) + "}\n";
  yaml += "team: {count: " + std::to_string(1 + in.byte() % 12) + ", spawn: {radius: " + format_number(in.in(0.0, 1.0) * side) +
          ", min_separation: " + format_number(in.in(0.0, 0.05) * side) + "}}\n";
  yaml += "controller: {law: " + std::string(in.byte() % 2 ? "lloyd" : "smooth") + ", gain: " + format_number(in.decade(-2, 3)) +
          ", max_speed: " + format_number(in.decade(-1, 2)) + "}\n";
  yaml += "radio: {range: " + format_number(in.decade(-2, 1) * side) + ", loss: " + format_number(in.in(0.0, 1.0)) +
          ", latency: " + format_number(0.01 * (in.byte() % 20)) + "}\n";
  yaml += "noise: {position: " + format_number(in.in(0.0, 0.2) * side) + "}\n";
  if (quadrotor) yaml += "vehicle: {model: quadrotor, altitude: " + format_number(in.decade(0, 2)) + ", takeoff: false}\n";
  try {
    voroswarm::sim::Simulation sim(voroswarm::scenario::parse_scenario(yaml, "fuzz.yaml"));
    for (int k = 0; k < 25 && !sim.finished(); ++k) {
      sim.step();
      for (std::size_t i = 0; i < sim.size(); ++i)
        if (sim.alive()[i] && !sim.true_positions_W()[i].allFinite()) voroswarm::fuzz::broken("a live agent's position is not finite");
    }
  } catch (const voroswarm::scenario::ScenarioError&) {
  }
  return 0;
}
