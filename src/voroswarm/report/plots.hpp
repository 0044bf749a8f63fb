#pragma once
// Pictures of a run: the metric curves, the final cells over the density with the trajectories
// that led there, and a quadrotor team's flight.
#include <string>

#include "voroswarm/sim/run.hpp"

namespace voroswarm::report {

/// H, A, E and the CVT error against time, one panel each.
std::string metrics_svg(const std::vector<sim::MetricsSample>& metrics, const std::string& title);

/// The domain, each agent's final limited cell (arcs drawn as arcs), its trajectory, start
/// (hollow) and end (filled) positions.
std::string cells_svg(const scenario::Scenario& scenario, const sim::RunResult& result, const std::string& title);

/// Each drone's commanded velocity (x and y) against time, one line per drone (the team's mean
/// and range for more than eight), as thesis fig. 4.7.
std::string commands_svg(const scenario::Scenario& scenario, const sim::RunResult& result, const std::string& title);

/// With the safety filter or clusters: each drone's least barrier value h / D² against time and,
/// in clusters, its formation CLF ν and slack ε (thesis fig. 4.15); lines per drone as above.
std::string safety_svg(const scenario::Scenario& scenario, const sim::RunResult& result, const std::string& title);

/// With perception: the target's true coordinates against the drones' estimates, the team's mean
/// estimate with ±2 s, and each drone's error, over time.
std::string perception_svg(const scenario::Scenario& scenario, const sim::RunResult& result, const std::string& title);

/// Quadrotor runs: altitude, tilt and rotor thrust against time, per vehicle (the team's mean and
/// range for more than eight), with the mission's phases, altitude, hover thrust and rotor limit.
std::string flight_svg(const scenario::Scenario& scenario, const sim::RunResult& result, const std::string& title);

}  // namespace voroswarm::report
