#include "voroswarm/agent/cluster.hpp"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::agent {

double FormationConfig::desired_distance_m(std::int32_t slot_a, std::int32_t slot_b) const {
  return 2.0 * radius_m * std::sin(std::numbers::pi * std::abs(slot_a - slot_b) / cluster_size);
}

void FormationConfig::validate() const {
  if (cluster_size < 0) throw std::invalid_argument("size: expected a whole number >= 0, got " + std::to_string(cluster_size));
  if (!(radius_m > 0.0 && std::isfinite(radius_m)))
    throw std::invalid_argument("radius: expected a finite number > 0, got " + format_number(radius_m));
  if (!(link_range_m > 0.0)) throw std::invalid_argument("link_range: expected a number > 0, got " + format_number(link_range_m));
  if (!(kappa_per_s > 0.0 && std::isfinite(kappa_per_s)))
    throw std::invalid_argument("kappa: expected a finite number > 0, got " + format_number(kappa_per_s));
  if (!(slack_weight > 0.0 && std::isfinite(slack_weight)))
    throw std::invalid_argument("slack_weight: expected a finite number > 0, got " + format_number(slack_weight));
}

void ClusterView::update(const FormationConfig& config, AgentId self, const Vec2& p_W, std::span<const NeighbourReport> heard,
                         std::span<const VirtualAgentNews> news, double oldest_s) {
  cluster = config.cluster_of(self);
  leads = true;
  mates.clear();
  other_psis_W.clear();
  other_stamps_s_.clear();
  Vec2 sum_W = p_W;
  for (std::size_t j = 0; j < heard.size(); ++j) {
    if (config.cluster_of(heard[j].sender_id) != cluster) continue;
    if (heard[j].sender_id < self) leads = false;
    mates.push_back({j, config.desired_distance_m(config.slot_of(self), config.slot_of(heard[j].sender_id))});
    sum_W += heard[j].p_W;
  }
  centroid_W = sum_W / static_cast<double>(mates.size() + 1);
  for (const VirtualAgentNews& n : news) {
    const std::int32_t theirs = config.cluster_of(n.sender_id);
    if (theirs == cluster) {
      if (n.psi_stamp_s > psi_stamp_s) psi_W = n.psi_W, psi_stamp_s = n.psi_stamp_s;
      continue;
    }
    if (n.psi_stamp_s < oldest_s) continue;
    // News comes sorted by sender, so a cluster's members are consecutive: one entry each.
    if (!other_psis_W.empty() && other_psis_W.back().id == theirs) {
      if (n.psi_stamp_s > other_stamps_s_.back()) other_psis_W.back().p_W = n.psi_W, other_stamps_s_.back() = n.psi_stamp_s;
    } else {
      other_psis_W.push_back({theirs, n.psi_W});
      other_stamps_s_.push_back(n.psi_stamp_s);
    }
  }
}

}  // namespace voroswarm::agent
