#pragma once
// Pictures of a run: the metric curves, and the final cells with the trajectories that led there.
#include <string>

#include "voroswarm/sim/run.hpp"

namespace voroswarm::report {

/// H, A, E and the CVT error against time, one panel each.
std::string metrics_svg(const std::vector<sim::MetricsSample>& metrics, const std::string& title);

/// The domain, each agent's final limited cell (arcs drawn as arcs), its trajectory, start
/// (hollow) and end (filled) positions.
std::string cells_svg(const scenario::Scenario& scenario, const sim::RunResult& result, const std::string& title);

}  // namespace voroswarm::report
