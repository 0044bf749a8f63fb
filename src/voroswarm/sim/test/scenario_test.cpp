#include "voroswarm/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace voroswarm {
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
  EXPECT_NE(error_of("domain:\n  polygon: [[0, 0], [4, 0], [1, 1], [0, 4]]\n").find("s.yaml:2: domain.polygon: domain polygon: vertex 2"),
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

}  // namespace
}  // namespace voroswarm
