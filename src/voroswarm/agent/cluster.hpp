#pragma once
// Clustered formations (thesis 4.2.3–4.2.5). The team is split into clusters of n drones, drone i
// in cluster ⌊i/n⌋ at slot i mod n. Each cluster k has a virtual agent ψ_k that does the coverage:
// it moves by Lloyd on its limited cell V_k = {q ∈ B(ψ_k, ρ) closer to ψ_k than to any other ψ_j}
// (eqs. 4.23–4.25), or along a path given in the mission. Its drones hold a regular n-gon of
// radius ρ around it — slots a and b at the chord D_ab = 2ρ sin(π|a − b|/n), for n = 3 the
// D_des = R_s sin 60° of eq. 4.17 with ρ = R_s/2 — by steering the cluster's centroid G_k to ψ_k
// (eq. 4.22) under the safety filter's formation terms, their cameras on ψ_k.
//
// Who moves ψ_k: the member with the lowest id among those it hears, itself included, leads. The
// leader advances ψ_k at its control ticks and stamps it; every member relays in its beacons the
// freshest ψ_k it holds (by the leader's stamp), so that a mate out of the leader's range still
// gets it and the other clusters learn it. A leader that falls silent is forgotten by its mates
// after the neighbour timeout; the next-lowest id then leads, continuing from the last ψ_k it
// held (or, holding none, from the centroid of the mates it hears).
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "voroswarm/agent/beacon.hpp"
#include "voroswarm/agent/inbox.hpp"
#include "voroswarm/agent/safety_filter.hpp"
#include "voroswarm/density/targets.hpp"

namespace voroswarm::agent {

struct FormationConfig {
  std::int32_t cluster_size = 0;  ///< n drones per cluster; 0: no clusters, every drone covers on its own
  double radius_m = 5.0;          ///< ρ: the formation's circle around ψ_k and ψ_k's sensing radius (thesis R_s/2) [m]
  double link_range_m = std::numeric_limits<double>::infinity();  ///< R_c: mates stay closer than this (h₂) [m]
  double kappa_per_s = 0.1;       ///< κ of the formation's CLF condition ν̇ <= −κ ν + ε (eq. 4.20) [1/s]
  double slack_weight = 1.0;      ///< w of ½ w ε² in the filter's cost: how dearly the formation yields (eq. 4.21)
  /// ψ_k(t) of cluster k along paths[k] (τ = t) instead of by Lloyd; clusters past the list use Lloyd.
  std::vector<density::TargetPath> paths;

  bool enabled() const { return cluster_size > 0; }
  std::int32_t cluster_of(AgentId id) const { return id / cluster_size; }
  std::int32_t slot_of(AgentId id) const { return id % cluster_size; }
  /// The formation's distance between the drones at slots a and b: 2ρ sin(π|a − b|/n) [m].
  double desired_distance_m(std::int32_t slot_a, std::int32_t slot_b) const;

  /// Throws std::invalid_argument naming the field of the first value out of range.
  void validate() const;
};

/// What a drone knows of its cluster at one tick, from what it heard.
struct ClusterView {
  std::int32_t cluster = 0;
  bool leads = false;                    ///< no mate with a lower id is heard
  std::optional<Vec2> psi_W;             ///< ψ_k as the freshest news has it [m]
  double psi_stamp_s = -std::numeric_limits<double>::infinity();  ///< when the leader set it [s]
  Vec2 centroid_W = Vec2::Zero();        ///< G_k of the drone's own estimate and its mates' [m]
  std::vector<MateTerm> mates;           ///< the mates heard, by their index in the neighbour list
  /// The other clusters' virtual agents heard of (id: the cluster), each the freshest news.
  std::vector<geometry::NeighbourPosition> other_psis_W;

  /// Folds in what the inbox holds for drone `self` at its estimate p_W: `heard`, the neighbours
  /// (sorted by sender id, index j ↔ the LocalView's neighbour j), and `news`, of virtual agents
  /// (sorted by sender id). ψ_k is replaced by fresher news only; news of another cluster's ψ
  /// older than oldest_s is ignored. Allocates only while buffers grow.
  void update(const FormationConfig& config, AgentId self, const Vec2& p_W, std::span<const NeighbourReport> heard,
              std::span<const VirtualAgentNews> news, double oldest_s);

 private:
  std::vector<double> other_stamps_s_;  // beside other_psis_W
};

}  // namespace voroswarm::agent
