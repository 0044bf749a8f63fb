#include "voroswarm/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace voroswarm::scenario {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    parse_coverage_scenario(yaml, "s.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ReadsTheIssueExample) {
  const auto s = parse_coverage_scenario(R"(
domain:
  polygon: [[0, 0], [50, 0], [50, 50], [0, 50]]
density:
  gaussians:
    - {mean: [35, 35], sigma: 5.0, weight: 1.0}
    - {mean: [10, 20], covariance: [[4, 1], [1, 9]], weight: 0.5}
sensing:
  range: 10.0
)", "s.yaml");
  EXPECT_DOUBLE_EQ(s.domain.area(), 2500.0);
  ASSERT_EQ(s.density.gaussians.size(), 2u);
  EXPECT_EQ(s.density.uniform_weight, 0.0);
  EXPECT_DOUBLE_EQ(s.density.gaussians[1].covariance()(1, 1), 9.0);
  EXPECT_DOUBLE_EQ(s.range_m, 10.0);
}

TEST(Scenario, DefaultsToUniformAndUnlimited) {
  const auto s = parse_coverage_scenario("domain: {polygon: [[0,0],[1,0],[0,1]]}\nsensing: {range: .inf}\n", "s.yaml");
  EXPECT_EQ(s.density.uniform_weight, 1.0);
  EXPECT_TRUE(std::isinf(s.range_m));
  const auto t = parse_coverage_scenario("domain: {polygon: [[0,0],[1,0],[0,1]]}\ndensity: []\n", "s.yaml");
  EXPECT_TRUE(t.density.gaussians.empty());
}

TEST(Scenario, ErrorsNameFileLineKeyAndExpectation) {
  const std::string base = "domain:\n  polygon: [[0, 0], [50, 0], [50, 50], [0, 50]]\n";
  EXPECT_EQ(error_of(base + "density:\n  gaussians:\n    - {mean: [1, 2], sigma: abc}\n"),
            "s.yaml:5: density.gaussians[0].sigma: expected a number, got 'abc'");
  EXPECT_EQ(error_of(base + "sensing:\n  range: -3\n"), "s.yaml:4: sensing.range: expected a number > 0, got '-3'");
  EXPECT_NE(error_of(base + "sensing:\n  rnage: 3\n").find("s.yaml:4: sensing.rnage: unknown key"), std::string::npos);
  EXPECT_NE(error_of("domain:\n  polygon: [[0, 0], [4, 0], [1, 1], [0, 4]]\n")
                .find("s.yaml:2: domain.polygon: domain polygon: vertex 2"),
            std::string::npos);
  EXPECT_NE(error_of("sensing: {range: 1}\n").find("domain: missing"), std::string::npos);
  EXPECT_NE(error_of(base + "density:\n  gaussians:\n    - {mean: [1, 2], sigma: 1, covariance: [[1,0],[0,1]]}\n")
                .find("exactly one of 'sigma' and 'covariance'"), std::string::npos);
  EXPECT_NE(error_of("domain: [1, 2\n").find("not valid YAML"), std::string::npos);
}

TEST(PositionsCsv, ReadsAndRejectsWithLineNumbers) {
  const auto agents = parse_positions_csv("id,x,y\n0,1.5,2\n7, 3 ,4e1\n", "p.csv");
  ASSERT_EQ(agents.size(), 2u);
  EXPECT_EQ(agents[1].id, 7);
  EXPECT_DOUBLE_EQ(agents[1].p_W.y(), 40.0);
  auto error = [](const std::string& text) {
    try {
      parse_positions_csv(text, "p.csv");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("x,y\n1,2\n"), "p.csv:1: expected the header 'id,x,y', got 'x,y'");
  EXPECT_EQ(error("id,x,y\n0,1,2\n0,3,4\n"), "p.csv:3: id: 0 appears twice");
  EXPECT_EQ(error("id,x,y\n0,1,nan\n"), "p.csv:2: y: expected a finite number, got 'nan'");
  EXPECT_EQ(error("id,x,y\n-1,1,2\n"), "p.csv:2: id: expected a non-negative integer, got '-1'");
  EXPECT_EQ(error("id,x,y\n"), "p.csv:1: no agents listed");
}


std::string scenario_error(const std::string& yaml, std::vector<std::string> sets = {}) {
  try {
    parse_scenario(yaml, "s.yaml", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

const char* kFullScenario = R"(
name: full example
seed: 1
duration: 120
domain: {square: 50}
team:
  count: 2
  positions: [[20, 20], [22, 21]]
controller: {law: lloyd, gain: 1.0, max_speed: 2.0}
radio: {range: 50, rate: 10, latency: 0.0, loss: 0.0}
noise: {position: 1.0}
)";

TEST(SimulationScenario, ReadsEveryGivenKeyAndDefaultsTheRest) {
  const Scenario s = parse_scenario(kFullScenario, "s.yaml");
  EXPECT_EQ(s.name, "full example");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.duration_s, 120.0);
  EXPECT_EQ(s.coverage.domain.area(), 2500.0);
  EXPECT_EQ(s.team.count, 2);
  EXPECT_EQ(s.team.positions_W[1], Vec2(22, 21));
  EXPECT_EQ(s.controller.law.max_speed, 2.0);
  EXPECT_EQ(s.radio.range_m, 50.0);
  EXPECT_EQ(s.noise.position_m, 1.0);
  EXPECT_EQ(s.time_step_s, 0.01);        // defaults
  EXPECT_EQ(s.controller.rate_hz, 10.0);
  EXPECT_EQ(s.metrics_rate_hz, s.log_rate_hz);
  EXPECT_TRUE(std::isinf(s.coverage.range_m));
}

TEST(SimulationScenario, OverridesReplaceAndCreateKeys) {
  const std::vector<std::string> sets = {"controller.gain=2.5", "sensing.range=10", "team.positions=[[1, 1], [2, 2], [3, 3]]",
                                         "team.count=3", "controller.law=smooth", "name=renamed"};
  const Scenario s = parse_scenario(kFullScenario, "s.yaml", sets);
  EXPECT_EQ(s.controller.law.gain, 2.5);
  EXPECT_EQ(s.controller.law.max_speed, 2.0);  // siblings kept
  EXPECT_EQ(s.coverage.range_m, 10.0);
  EXPECT_EQ(s.team.positions_W.size(), 3u);
  EXPECT_EQ(s.controller.law.law, coverage::ControlLaw::smooth);
  EXPECT_EQ(s.name, "renamed");
}

TEST(SimulationScenario, ErrorsBlameTheFileLineOrTheOverride) {
  EXPECT_EQ(scenario_error(kFullScenario, {"controller.gain=fast"}),
            "--set controller.gain=fast: controller.gain: expected a number, got 'fast'");
  EXPECT_EQ(scenario_error(kFullScenario, {"controller"}), "--set controller: expected key=value, e.g. controller.gain=2");
  EXPECT_NE(scenario_error(kFullScenario, {"radio.rnage=3"}).find("--set radio.rnage=3: radio.rnage: unknown key"),
            std::string::npos);
  EXPECT_EQ(scenario_error(std::string(kFullScenario) + "time_step: 0.03\n"),
            "s.yaml:12: controller.rate: a period of 1/10 s is not a whole number of time steps of 0.03 s");
  EXPECT_NE(scenario_error(kFullScenario, {"team.count=5"}).find("team.count: 5 disagrees with the 2 team.positions given"),
            std::string::npos);
  EXPECT_NE(scenario_error(kFullScenario, {"radio.loss=1.5"}).find("expected a probability in [0, 1]"), std::string::npos);
  EXPECT_NE(scenario_error(kFullScenario, {"controller.law=pid"}).find("controller.law"), std::string::npos);
  EXPECT_NE(scenario_error(kFullScenario, {"vehicle.model=boat"}).find("expected single_integrator or quadrotor, got 'boat'"),
            std::string::npos);
  EXPECT_NE(scenario_error("domain: {square: 5, polygon: [[0,0],[1,0],[0,1]]}\n").find("exactly one of 'polygon', 'square', 'wgs84' and 'geojson'"),
            std::string::npos);
  EXPECT_NE(scenario_error(kFullScenario, {"vehicle.mass=2"}).find("vehicle.mass: applies to model quadrotor only"),
            std::string::npos);
  EXPECT_NE(scenario_error(kFullScenario, {"vehicle.model=quadrotor", "vehicle.max_rotor_thrust=3"})
                .find("less than the weight"), std::string::npos);
  EXPECT_NE(scenario_error(kFullScenario, {"vehicle.model=quadrotor", "vehicle.controller_rate=300"})
                .find("vehicle.controller_rate: a period of 1/300 s is not a whole number of time steps of 0.002 s"),
            std::string::npos);
}

TEST(SimulationScenario, TheResolvedScenarioReadsBackEqual) {
  const Scenario s = parse_scenario(std::string(kFullScenario) + R"(
density:
  uniform: 0.25
  gaussians:
    - {mean: [35, 35], sigma: 0.3, weight: 1.0}
    - {mean: [10, 20], covariance: [[4, 1], [1, 9]], weight: 0.5}
)", "s.yaml", std::vector<std::string>{"controller.max_speed=0.1", "radio.latency=0.07"});
  const std::string yaml = to_yaml(s);
  const Scenario t = parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(to_yaml(t), yaml);
  EXPECT_EQ(t.controller.law.max_speed, 0.1);
  EXPECT_EQ(t.radio.latency_s, 0.07);
  ASSERT_EQ(t.coverage.density.gaussians.size(), 2u);
  EXPECT_EQ(t.coverage.density.gaussians[0].cholesky(), s.coverage.density.gaussians[0].cholesky());
  EXPECT_EQ(t.coverage.density.gaussians[1].covariance(), s.coverage.density.gaussians[1].covariance());
  EXPECT_EQ(t.coverage.density.uniform_weight, 0.25);
  EXPECT_TRUE(std::isinf(t.radio.timeout_s) == std::isinf(s.radio.timeout_s));
}

TEST(SimulationScenario, QuadrotorDefaultsAndItsResolvedFileReadBackEqual) {
  const Scenario s = parse_scenario(kFullScenario, "s.yaml", std::vector<std::string>{
      "vehicle={model: quadrotor, mass: 2.0, gains: {k_I: 0.5}, heading: {mode: face_point, point: [3, 4]}}",
      "wind={velocity: [1, 0, 0], gust_std: 0.5}"});
  EXPECT_EQ(s.vehicle.model, VehicleModel::quadrotor);
  EXPECT_TRUE(s.vehicle.takeoff);                 // on by default for the quadrotor
  EXPECT_EQ(s.time_step_s, 0.002);                // 500 Hz physics unless the file says otherwise
  EXPECT_EQ(quadrotor_config(s).controller_period_steps, 5);
  EXPECT_EQ(quadrotor_config(s).limits.max_speed_m_s, 2.0);  // the controller's cap reaches the vehicle
  EXPECT_EQ(s.vehicle.quadrotor.body.mass_kg, 2.0);
  EXPECT_EQ(s.vehicle.quadrotor.gains.k_I, 0.5);
  EXPECT_EQ(s.vehicle.heading.point_W, Vec2(3, 4));
  EXPECT_EQ(s.wind.gust_std_m_s, 0.5);
  const std::string yaml = to_yaml(s);
  EXPECT_EQ(to_yaml(parse_scenario(yaml, "resolved.yaml")), yaml);
}

}  // namespace
}  // namespace voroswarm::scenario

namespace voroswarm::scenario {
namespace {

TEST(SimulationScenario, ASectionSetAsAMappingChangesOnlyTheKeysItNames) {
  const std::string file = std::string(kFullScenario) + "vehicle: {model: quadrotor}\nwind: {velocity: [1, 2, 0], gust_time_constant: 3}\n";
  const Scenario s =
      parse_scenario(file, "s.yaml", std::vector<std::string>{"radio={range: 20, loss: 0.1}", "wind={gust_std: 0.5}"});
  EXPECT_EQ(s.radio.range_m, 20.0);
  EXPECT_EQ(s.radio.loss, 0.1);
  EXPECT_EQ(s.radio.rate_hz, 10.0);      // from the file
  EXPECT_EQ(s.wind.gust_time_constant_s, 3.0);  // from the file, not the default 2
  EXPECT_EQ(s.wind.velocity_W, Vec3(1, 2, 0));
  EXPECT_EQ(s.wind.gust_std_m_s, 0.5);
  // A plain value still replaces what was there, mapping or not.
  EXPECT_EQ(
      parse_scenario(file, "s.yaml", std::vector<std::string>{"team.positions=[[5, 5]]", "team.count=1"}).team.positions_W.size(),
      1u);
}

TEST(SimulationScenario, AScenarioBuiltInCodeIsCheckedLikeAFile) {
  const Scenario good = parse_scenario(kFullScenario, "s.yaml");
  EXPECT_NO_THROW(validate(good));
  auto error = [](const Scenario& s) {
    try {
      validate(s);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Scenario s = good;
  s.radio.loss = 1.5;
  EXPECT_EQ(error(s), "radio.loss: expected a probability in [0, 1], got 1.5");
  s = good;
  s.controller.rate_hz = 30.0;
  EXPECT_EQ(error(s), "controller.rate: a period of 1/30 s is not a whole number of time steps of 0.01 s");
  s = good;
  s.team.count = 3;
  EXPECT_EQ(error(s), "team.count: 3 disagrees with the 2 team.positions given");
  s = good;
  s.vehicle.heading.min_distance_m = -1.0;
  EXPECT_EQ(error(s), "vehicle.heading.min_distance: expected a finite number >= 0, got -1");
  s = good;
  s.vehicle.model = VehicleModel::quadrotor;  // with the 0.01 s step of a single integrator: 100 Hz divides, but
  s.vehicle.quadrotor.rotors.max_thrust_N = 1.0;  // four rotors of 1 N cannot lift 1.5 kg
  EXPECT_NE(error(s).find("vehicle: "), std::string::npos) << error(s);
  scenario::RadioConfig radio;
  radio.loss = -0.1;
  try {
    radio.validate();
    ADD_FAILURE() << "a negative loss passed";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), "radio.loss: expected a probability in [0, 1], got -0.1");
  }
  VehicleConfig vehicle;
  vehicle.quadrotor.body.mass_kg = -1.0;  // a quadrotor-only key: checked only when it applies
  EXPECT_NO_THROW(vehicle.validate());
  vehicle.model = VehicleModel::quadrotor;
  EXPECT_THROW(vehicle.validate(), ScenarioError);
  s = good;
  s.duration_s = 5.0;
  s.vehicle.takeoff = true;  // 10 m at 1 m/s + 2 s, twice: more than 5 s
  EXPECT_NE(error(s).find("duration: 5 s leaves no time for coverage"), std::string::npos) << error(s);
}

// The keys of a resolved scenario, found by walking its YAML (independently of the key table).
void leaf_paths(const YAML::Node& n, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& entry : n) {
    const std::string path = prefix.empty() ? entry.first.as<std::string>() : prefix + "." + entry.first.as<std::string>();
    if (entry.second.IsMap()) leaf_paths(entry.second, path, out);
    else out.push_back(path);
  }
}

// Lloyd's held step moves an agent by k T (C − p): e ← (1 − k T) e diverges for k T >= 2.
TEST(SimulationScenario, WarnsOfALloydStepThatCannotConverge) {
  const std::string base = "domain: {square: 50}\nteam: {count: 3}\n";
  EXPECT_TRUE(scenario_warnings(parse_scenario(base, "s.yaml", std::vector<std::string>{"controller.gain=19"})).empty());
  const std::vector<std::string> w = scenario_warnings(parse_scenario(base, "s.yaml", std::vector<std::string>{"controller.gain=150"}));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("controller.gain = 150"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("k T = 15"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("diverge"), std::string::npos) << w[0];
  // At 20 Hz the same gain takes half the step: 7.5, still too large; gain 39 at 20 Hz is fine.
  EXPECT_EQ(scenario_warnings(parse_scenario(base, "s.yaml", std::vector<std::string>{"controller.gain=39", "controller.rate=20"})).size(), 0u);
  // Quadrotors fly the command through their own dynamics; the bound is not theirs.
  EXPECT_TRUE(scenario_warnings(parse_scenario(base + "vehicle: {model: quadrotor}\n", "s.yaml",
                                               std::vector<std::string>{"controller.gain=150"}))
                  .empty());
}

// Clusters: mates spawned up to 2 × spawn radius apart may start beyond the link range; a team
// that is no multiple of the cluster size leaves the last cluster short.
TEST(SimulationScenario, WarnsOfClustersThatStartOutsideTheirLinksOrShort) {
  const std::string base = "domain: {square: 50}\nsensing: {range: 10}\nteam: {count: 6, spawn: {radius: 4}}\nclusters: {size: 3, link_range: 10}\n";
  EXPECT_TRUE(scenario_warnings(parse_scenario(base, "s.yaml")).empty());
  const std::vector<std::string> wide = scenario_warnings(parse_scenario(base, "s.yaml", std::vector<std::string>{"team.spawn.radius=5"}));
  ASSERT_EQ(wide.size(), 1u);
  EXPECT_NE(wide[0].find("clusters.link_range = 10 m"), std::string::npos) << wide[0];
  const std::vector<std::string> short_one = scenario_warnings(parse_scenario(base, "s.yaml", std::vector<std::string>{"team.count=7"}));
  ASSERT_EQ(short_one.size(), 1u);
  EXPECT_NE(short_one[0].find("the last cluster has 1 drone, holding its slot"), std::string::npos) << short_one[0];
  // Quadrotors at 1.5 m/s: 10 − 1.5 (0.1 + 0.1 + 2 · 0.45) = 8.35 m of link left, below 5√3 m.
  const std::vector<std::string> tight = scenario_warnings(parse_scenario(
      base, "s.yaml", std::vector<std::string>{"vehicle.model=quadrotor", "controller.max_speed=1.5", "team.spawn.radius=1"}));
  ASSERT_EQ(tight.size(), 1u);
  EXPECT_NE(tight[0].find("leaves 8.35 m, below the formation's widest distance 8.66"), std::string::npos) << tight[0];
}

// What a file or an override gives but cannot mean: each an error at its line (or override).
TEST(SimulationScenario, InputThatWouldBeIgnoredOrGuessedIsRefusedWhereItIs) {
  const std::string q = "domain: {square: 50}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {q + "duration:\n", "s.yaml:2: duration: expected a value, got nothing (leave the key out for its default)"},
      {q + "sensing: {range: }\n", "s.yaml:2: sensing.range: expected a value, got nothing (leave the key out for its default)"},
      {q + "duration: 5\nduration: 6\n", "s.yaml:3: duration: given twice (first at line 2)"},
      {q + "density: {gaussians: [{mean: [1, 1], sigma: .inf}]}\n",
       "s.yaml:2: density.gaussians[0].sigma: expected a finite number > 0, got '.inf'"},
      {q + "density: {uniform: 0, gaussians: [{mean: [1, 1], sigma: 1, weight: 0}]}\n",
       "s.yaml:2: density: is zero everywhere: uniform 0 and every Gaussian of weight 0"},
      {q + "wind: {velocity: [1, 0, 0]}\n",
       "s.yaml:2: wind: has no effect on single integrators (vehicle.model: single_integrator); set vehicle.model: quadrotor or "
       "leave wind out"},
      {q + "team: {positions: [[1, 1], [2, 2]], spawn: {radius: 3}}\n",
       "s.yaml:2: team.spawn.radius: applies to a spawned team only, not with team.positions"},
      {q + "duration: 5\n---\nduration: 6\n", "s.yaml:3: a second YAML document; a scenario file holds one"},
      {",\n" + q, "s.yaml:1: unexpected ',' outside a [ ] or { } collection"},
      {q + "...\n,\n", "s.yaml:3: unexpected ',' outside a [ ] or { } collection"},
      {q + "duration: 5.005\n", "s.yaml:2: duration: 5.005 s is not a whole number of time steps of 0.01 s (500.5)"},
      {q + "clusters: {kappa: 0.2}\n", "s.yaml:2: clusters.kappa: applies with clusters.size > 0 only"},
      {q + "clusters: {size: 3}\n", "s.yaml:2: clusters.radius: missing (needed with an unlimited sensing.range)"},
      {q + "sensing: {range: 10}\nclusters: {size: 3, link_range: 1.5}\nsafety: {enabled: true}\n",
       "s.yaml:3: clusters.link_range: 1.5 m is not above safety.min_separation (2 m): no distance keeps a cluster both linked and safe"},
      {q + "sensing: {range: 10}\nclusters: {size: 3, paths: [{circle: {center: [1, 1], radius: 1}, speed: 1, clockwise: 1}]}\n",
       "s.yaml:3: clusters.paths[0].clockwise: expected true or false, got '1'"},
      {q + "sensing: {range: 10}\nclusters: {size: 3, paths: [{line: [[1, 1], [2, 2]], speed: 1, clockwise: true}]}\n",
       "s.yaml:3: clusters.paths[0].clockwise: applies to circle only"},
  };
  for (const auto& [yaml, message] : cases) EXPECT_EQ(scenario_error(yaml), message) << yaml;
  EXPECT_EQ(scenario_error(q, {"foo.bar=1"}).substr(0, 32), "--set foo.bar=1: foo: unknown ke");
  EXPECT_EQ(scenario_error(q, {"duration="}), "--set duration=: duration: expected a value, got nothing (leave the key out for its default)");
  EXPECT_EQ(scenario_error(q, {"team.positions=[[1, 1]],"}),
            "--set team.positions=[[1, 1]],: line 1: unexpected ',' outside a [ ] or { } collection");
  EXPECT_EQ(scenario_error(q + "radio: {range: 20}\n", {"radio={{range: 20}: 50}"}),
            "--set radio={{range: 20}: 50}: a key must be a name, not a mapping or a list");
  EXPECT_EQ(scenario_error(q, {"team="}), "--set team=: team: expected a value, got nothing (leave the key out for its default)");
}

TEST(PositionsCsv, AByteOrderMarkIsNoPartOfTheHeader) {
  const std::vector<AgentPosition> p = parse_positions_csv("\xEF\xBB\xBFid,x,y\n0,1,2\n", "p.csv");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].p_W, Vec2(1, 2));
}

TEST(ScenarioReference, DocsScenarioMdIsCurrentAndListsEveryKeyAResolvedScenarioHolds) {
  std::ifstream file(std::string(VOROSWARM_SOURCE_DIR) + "/docs/scenario.md", std::ios::binary);
  ASSERT_TRUE(file) << "docs/scenario.md is missing";
  std::ostringstream text;
  text << file.rdbuf();
  EXPECT_EQ(text.str(), scenario_reference_markdown()) << "regenerate it: build/release/apps/voroswarm keys > docs/scenario.md";
  // A spawned quadrotor team facing a point, with a spawn centre, a name, a detectable target
  // and perception, an event and a ground station, obstacles, clusters and a hemisphere with a
  // radius change and a Gaussian, writes every key there is but team.positions, which
  // excludes team.spawn.
  const Scenario s = parse_scenario(std::string(kFullScenario) + "description: d\n", "s.yaml", std::vector<std::string>{
      "vehicle={model: quadrotor, heading: {mode: face_point, point: [1, 2]}}", "team={count: 2, spawn: {center: [25, 25]}}",
      "team.positions=[]", "density.targets=[{at: [5, 5], sigma: 2, detectable: true}]", "perception.enabled=true", "events=[{t: 30, fail: 1}]", "uplink.position=[3, 4]", "obstacles=[{center: [9, 9], radius: 1}]",
      "clusters={size: 3, radius: 4, paths: [{circle: {center: [5, 5], radius: 2}, speed: 1, clockwise: true}]}",
      "hemisphere={start: 40, end: 80, center: [20, 20, 1], radius_changes: [[60, 10]], min_elevation: 0.2, density: {gaussians: [{elevation: 0.5, azimuth: 1, sigma: 0.3}]}}"});
  std::vector<std::string> paths;
  leaf_paths(YAML::Load(to_yaml(s)), "", paths);
  std::size_t rows = 0;  // the reference's table rows, one per key
  for (std::size_t at = text.str().find("\n| `"); at != std::string::npos; at = text.str().find("\n| `", at + 1)) ++rows;
  EXPECT_EQ(paths.size() + 1, rows);
  EXPECT_EQ(std::count(paths.begin(), paths.end(), "team.positions"), 0);
  EXPECT_EQ(rows, 117u);  // 10 at the top level, 107 in the sections (counted by hand in docs/scenario.md)
  for (const std::string& path : paths) {  // "domain.polygon" is the written form of the key "domain"
    const std::string key = path == "domain.polygon" ? "domain" : path;
    EXPECT_NE(text.str().find("| `" + key + "` |"), std::string::npos) << key << " is not in docs/scenario.md";
    EXPECT_TRUE(is_scenario_key(key)) << key;
  }
  EXPECT_FALSE(is_scenario_key("radio.rnage"));
  EXPECT_TRUE(is_scenario_key("vehicle.gains"));
  EXPECT_TRUE(is_scenario_key("domain.square"));
  EXPECT_FALSE(is_scenario_key("domain.circle"));
}

}  // namespace
}  // namespace voroswarm::scenario

namespace voroswarm::scenario {
namespace {

const char* kTracking = R"(
duration: 60
domain: {square: 100}
team: {count: 3, spawn: {radius: 10}}
)";

// Targets and team events read back from the resolved scenario as they were given, and every
// ill-formed one is refused naming the key and the line.
TEST(ScenarioTargets, ReadBackAndBadOnesAreNamed) {
  const std::string good = std::string(kTracking) + R"(density:
  targets:
    - {at: [10, 20], jumps: [{t: 5, to: [30, 40]}, {t: 9, to: [50, 60]}], sigma: 4, weight: 2, appear: 1, disappear: 50}
    - {circle: {center: [50, 50], radius: 20}, speed: 3, phase: 0.5, covariance: [[9, 1], [1, 4]]}
    - {waypoints: [[0, 0], [10, 0], [10, 10]], speed: 2, loop: true, sigma: 3}
    - {line: [[0, 0], [30, 40]], speed: 1, sigma: 3}
    - {lissajous: {center: [50, 50], amplitude: [20, 10], frequency: [0.1, 0.2]}, sigma: 5}
    - {at: [70, 70], sigma: [[0, 5], [40, 15]], weight: [[10, 1], [30, 0.25]]}
events:
  - {t: 10, fail: 1, then: hover}
  - {t: 20, join: [40, 40]}
  - {t: 30, fail: 3, then: drop}
uplink: {rate: 2, latency: 0.1, loss: 0.2, range: 300, position: [0, 0]}
)";
  const Scenario s = parse_scenario(good, "s.yaml");
  ASSERT_EQ(s.coverage.targets.size(), 6u);
  EXPECT_NEAR(s.coverage.targets[5].weight_at(20), 0.625, 1e-15);
  EXPECT_NEAR(s.coverage.targets[5].covariance_at(20)(1, 1), 100.0, 1e-12);
  EXPECT_EQ(s.coverage.targets[0].path.jumps.size(), 2u);
  EXPECT_EQ(s.coverage.targets[1].covariance_m2(0, 1), 1.0);
  EXPECT_TRUE(s.coverage.targets[2].path.loop);
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events[1].kind, TeamEvent::Kind::join);
  EXPECT_EQ(s.uplink.position_W, Vec2(0, 0));
  const Scenario again = parse_scenario(to_yaml(s), "resolved.yaml");
  EXPECT_EQ(to_yaml(again), to_yaml(s));
  for (double t : {0.5, 3.0, 7.0, 33.3})
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_EQ(again.coverage.targets[k].mean_W(t), s.coverage.targets[k].mean_W(t)) << k << " at " << t;
      EXPECT_EQ(again.coverage.targets[k].weight_at(t), s.coverage.targets[k].weight_at(t)) << k << " at " << t;
      EXPECT_EQ(again.coverage.targets[k].covariance_at(t), s.coverage.targets[k].covariance_at(t)) << k << " at " << t;
    }

  const std::string base = std::string(kTracking) + "density:\n  targets:\n";
  EXPECT_EQ(scenario_error(base + "    - {at: [1, 1], jumps: [{t: 9, to: [2, 2]}, {t: 5, to: [3, 3]}], sigma: 2}\n"),
            "s.yaml:7: density.targets[0].jumps[1].t: 5 s is not after the jump before it (9 s)");
  EXPECT_EQ(scenario_error(base + "    - {at: [1, 1], sigma: 0}\n"),
            "s.yaml:7: density.targets[0].sigma: expected a finite number > 0, got '0'");
  EXPECT_EQ(scenario_error(base + "    - {at: [1, 1], sigma: -2}\n"),
            "s.yaml:7: density.targets[0].sigma: expected a finite number > 0, got '-2'");
  EXPECT_EQ(scenario_error(base + "    - {at: [1, 1], sigma: 2, appear: 30, disappear: 20}\n"),
            "s.yaml:7: density.targets[0].disappear: 20 s is not after appear (30 s): the target never exists");
  EXPECT_EQ(scenario_error(base + "    - {at: [1, 1], sigma: [[0, 2], [0, 3]]}\n"),
            "s.yaml:7: density.targets[0].sigma[1]: 0 s is not after the time before it (0 s)");
  EXPECT_EQ(scenario_error(base + "    - {at: [1, 1], sigma: [[0, 2], [5, 0]]}\n"),
            "s.yaml:7: density.targets[0].sigma[1]: expected a value > 0, got 0");
  EXPECT_EQ(scenario_error(base + "    - {circle: {center: [1, 1], radius: 5}, sigma: 2}\n"),
            "s.yaml:7: density.targets[0].speed: missing: a moving target needs a speed > 0");
  EXPECT_EQ(scenario_error(base + "    - {waypoints: [[1, 1], [2, 2]], at: [1, 1], speed: 1, sigma: 2}\n"),
            "s.yaml:7: density.targets[0]: expected exactly one of 'at', 'waypoints', 'line', 'circle' and 'lissajous'");
  EXPECT_EQ(scenario_error(base + "    - {waypoints: [[1, 1], [2, 2]], jumps: [{t: 1, to: [3, 3]}], speed: 1, sigma: 2}\n"),
            "s.yaml:7: density.targets[0].jumps: a target that jumps stands still between jumps: give it 'at'");

  EXPECT_EQ(scenario_error(std::string(kTracking) + "events:\n  - {t: 10, fail: 7}\n"),
            "s.yaml:6: events: [0].fail: no drone 7 in the team at 10 s (ids 0 to 2)");
  EXPECT_EQ(scenario_error(std::string(kTracking) + "events:\n  - {t: 10, join: [140, 50]}\n"),
            "s.yaml:6: events: [0].join: (140, 50) lies outside the domain");
  EXPECT_EQ(scenario_error(std::string(kTracking) + "events:\n  - {t: 20, fail: 1}\n  - {t: 10, fail: 2}\n"),
            "s.yaml:7: events[1].t: 10 s is before the event listed before it (20 s): list events in time order");
  EXPECT_EQ(scenario_error(std::string(kTracking) + "events:\n  - {t: 20, fail: 1}\n  - {t: 30, fail: 1}\n"),
            "s.yaml:6: events: [1].fail: drone 1 has failed already");
  EXPECT_EQ(scenario_error(std::string(kTracking) + "events:\n  - {t: 70, fail: 1}\n"), "");  // after the end: it does not happen
  EXPECT_EQ(scenario_error(std::string(kTracking) + "uplink: {rate: 2}\n"),
            "s.yaml:5: uplink.rate: applies to a scenario with density.targets only");
}

}  // namespace
}  // namespace voroswarm::scenario

namespace voroswarm::scenario {
namespace {

std::string mission_error_of(const std::string& hemisphere) {
  try {
    parse_scenario(std::string(kFullScenario) + hemisphere, "s.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// The hemisphere phase as the drones are briefed with it: the stretch in the mission, the
// centre (by default the domain's centroid on the ground), the radius changes and the Gaussian
// about its elevation and azimuth; and each bad value blamed on its line and key.
TEST(Scenario, ReadsTheHemispherePhaseAndNamesItsBadValues) {
  const Scenario s = parse_scenario(std::string(kFullScenario) + R"(hemisphere:
  start: 30
  end: 90
  radius_changes: [[60, 10]]
  density: {gaussians: [{elevation: 0.5, azimuth: 1.5707963267948966, sigma: 0.3, weight: 2}]}
)", "s.yaml");
  const agent::AgentConfig a = agent_config(s);
  EXPECT_EQ(a.mission.phase_at(29.9), agent::MissionPhase::coverage);
  EXPECT_EQ(a.mission.phase_at(30.0), agent::MissionPhase::hemisphere);
  EXPECT_EQ(a.mission.phase_at(90.0), agent::MissionPhase::coverage);
  EXPECT_EQ(a.hemisphere.centre_W, Vec3(25, 25, 0));
  EXPECT_EQ(a.hemisphere.radius_at(59.0), 15.0);
  EXPECT_EQ(a.hemisphere.radius_at(60.0), 10.0);
  EXPECT_EQ(a.hemisphere.density.uniform_weight, 0.0);
  ASSERT_EQ(a.hemisphere.density.gaussians.size(), 1u);
  EXPECT_LT((a.hemisphere.density.gaussians[0].mean - Vec3(0, std::cos(0.5), std::sin(0.5))).norm(), 1e-15);
  EXPECT_EQ(a.hemisphere.density.gaussians[0].weight, 2.0);
  EXPECT_EQ(to_yaml(parse_scenario(to_yaml(s), "again.yaml")), to_yaml(s));

  EXPECT_EQ(mission_error_of("hemisphere: {start: 130}\n"), "s.yaml:12: hemisphere.start: 130 s is outside coverage, from 0 s to 120 s");
  EXPECT_EQ(mission_error_of("hemisphere: {start: 30, end: 20}\n"), "s.yaml:12: hemisphere.end: 20 s is not after hemisphere.start = 30 s");
  EXPECT_EQ(mission_error_of("hemisphere: {start: 30, radius_changes: [[60, 10], [50, 12]]}\n"),
            "s.yaml:12: hemisphere.radius_changes[1]: 50 s is not after the change before it");
  EXPECT_EQ(mission_error_of("hemisphere: {radius: 10}\n"), "s.yaml:12: hemisphere.radius: applies with hemisphere.start only");
  EXPECT_NE(mission_error_of("hemisphere: {start: 30, density: {gaussians: [{elevation: 2, azimuth: 0, sigma: 1}]}}\n")
                .find("hemisphere.density.gaussians[0].elevation: expected an angle in [-1.5708, 1.5708]"),
            std::string::npos);
}

}  // namespace
}  // namespace voroswarm::scenario
