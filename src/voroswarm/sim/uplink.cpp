#include "voroswarm/sim/uplink.hpp"

#include "voroswarm/sim/random.hpp"

namespace voroswarm::sim {

Uplink::Uplink(const scenario::UplinkConfig& config, const Vec2& station_W, std::uint64_t seed)
    : config_(config), station_W_(station_W), seed_(seed) {
  config_.validate();
}

void Uplink::send(double now_s, density::Density truth) {
  ++sent_;
  in_flight_.push_back(Update{now_s + config_.latency_s, sent_, agent::DensityBelief(std::move(truth), now_s)});
}

void Uplink::deliver(double now_s, std::span<const agent::AgentId> ids, std::span<const Vec2> p_true_W,
                     std::span<const std::uint8_t> listening,
                     const std::function<void(std::size_t, const agent::DensityBelief&)>& receive) {
  const double range_sq = config_.range_m * config_.range_m;
  // A nanosecond of tolerance keeps an update due exactly now from slipping to the next step.
  while (!in_flight_.empty() && in_flight_.front().due_s <= now_s + 1e-9) {
    const Update& u = in_flight_.front();
    for (std::size_t k = 0; k < ids.size(); ++k) {
      if (!listening[k] || !((p_true_W[k] - station_W_).squaredNorm() < range_sq)) continue;
      if (config_.loss > 0.0 && uniform_from_keys(seed_, RandomPurpose::uplink_loss, u.number,
                                                  static_cast<std::uint64_t>(ids[k]), 0) < config_.loss)
        continue;
      receive(k, u.belief);
      ++delivered_;
    }
    in_flight_.pop_front();
  }
}

}  // namespace voroswarm::sim
