#pragma once
// Where the team starts (thesis 3.2.1): explicit positions, checked, or random positions near a
// centre, each at least a minimum separation from those already placed.
#include <cstddef>
#include <vector>

#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::sim {

/// The start positions, in agent id order. Explicit positions must lie in Q and not coincide.
/// Spawned ones are drawn uniformly in the disk (center, radius) ∩ Q from the run's seed and kept
/// when at least min_separation from every agent placed before (rejection sampling), numbered in
/// the order drawn or, for a team of kHilbertNumberedTeam or more, along the Hilbert curve through
/// their bounding box. Throws ScenarioError naming the key when the centre is outside Q or the
/// disk cannot hold the team.
std::vector<Vec2> initial_positions(const scenario::Scenario& scenario);

/// The team size from which spawned drones are numbered along a Hilbert curve.
inline constexpr std::size_t kHilbertNumberedTeam = 1000;

}  // namespace voroswarm::sim
