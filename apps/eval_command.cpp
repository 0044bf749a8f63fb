// `voroswarm eval`: the observer's metrics and per-agent cells of one team configuration.
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "apps/commands.hpp"
#include "apps/default_scenario.hpp"
#include "voroswarm/coverage/metrics.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::apps {
namespace {

struct EvalOptions {
  std::string scenario_path;
  std::string positions_path;
  int indent = 2;
  std::size_t threads = 0;
};

nlohmann::json number_or_null(std::optional<double> v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json evaluate(const scenario::CoverageScenario& scenario, const std::vector<scenario::AgentPosition>& agents,
                        std::size_t threads) {
  std::vector<Vec2> positions;
  for (const scenario::AgentPosition& a : agents) positions.push_back(a.p_W);
  coverage::CoverageObserver observer(scenario.domain, scenario.density, scenario.range_m);
  std::optional<parallel::ThreadPool> pool;
  if (parallel::thread_count(threads) > 1 && positions.size() > 1) pool.emplace(threads);
  const coverage::CoverageMetrics& m = observer.evaluate(positions, pool ? &*pool : nullptr);
  nlohmann::json out;
  out["n"] = agents.size();
  out["range"] = std::isfinite(scenario.range_m) ? nlohmann::json(scenario.range_m) : nlohmann::json(nullptr);
  out["H"] = m.H;
  out["A"] = m.A;
  out["E"] = number_or_null(m.E);
  out["cvt_error"] = m.cvt_error_m;
  nlohmann::json& list = out["agents"] = nlohmann::json::array();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const coverage::AgentCellSummary& cell = m.agents[i];
    list.push_back({{"id", agents[i].id},
                    {"area", cell.area_m2},
                    {"mass", cell.mass},
                    {"centroid", {cell.centroid_W.x(), cell.centroid_W.y()}}});
  }
  return out;
}

void run_eval(const EvalOptions& options) {
  const bool builtin = options.scenario_path.empty();
  if (builtin != options.positions_path.empty())
    throw scenario::ScenarioError("eval: give both --scenario and --positions, or neither for the built-in default");
  const scenario::CoverageScenario scenario =
      builtin ? scenario::parse_coverage_scenario(kDefaultScenarioYaml, "(built-in default scenario)")
              : scenario::load_coverage_scenario(options.scenario_path);
  const std::vector<scenario::AgentPosition> agents =
      builtin ? scenario::parse_positions_csv(kDefaultPositionsCsv, "(built-in default positions)")
              : scenario::read_positions_csv(options.positions_path);
  nlohmann::json out = evaluate(scenario, agents, options.threads);
  out["scenario"] = builtin ? "(built-in default: thesis 3.2.2 field test, 7 drones, r = 50 m)" : options.scenario_path;
  std::cout << out.dump(options.indent) << "\n";
}

}  // namespace

void register_eval(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* eval = app.add_subcommand("eval", "Coverage metrics H, A, E, CVT error and per-agent cells of a configuration");
  eval->add_option("--scenario", options->scenario_path, "Scenario YAML (domain, density, sensing range)");
  eval->add_option("--positions", options->positions_path, "CSV with header id,x,y");
  // Bounded: nlohmann::json writes past its indentation buffer for large widths.
  eval->add_option("--indent", options->indent, "JSON indentation, -1 to 16 (-1: one line)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 16));
  add_threads_option(*eval, options->threads);
  set_action(*eval, [options] { run_eval(*options); }, "internal error");
}

}  // namespace voroswarm::apps
