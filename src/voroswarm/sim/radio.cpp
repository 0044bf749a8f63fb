#include "voroswarm/sim/radio.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "voroswarm/sim/random.hpp"

namespace voroswarm::sim {

Radio::Radio(const scenario::RadioConfig& config, std::uint64_t seed) : config_(config), seed_(seed) { config_.validate(); }

void Radio::place_antennas(std::span<const agent::AgentId> ids, std::span<const Vec2> p_true_W,
                           std::span<const std::uint8_t> alive) {
  if (ids.size() != p_true_W.size() || ids.size() != alive.size())
    throw std::invalid_argument("Radio::place_antennas: ids, positions and alive flags differ in length");
  ++round_;
  ids_.assign(ids.begin(), ids.end());
  p_true_W_.assign(p_true_W.begin(), p_true_W.end());
  alive_.assign(alive.begin(), alive.end());
  std::fill(slot_of_id_.begin(), slot_of_id_.end(), -1);
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    if (ids_[k] < 0) throw std::invalid_argument("Radio::place_antennas: agent id " + std::to_string(ids_[k]) + " is negative");
    const auto id = static_cast<std::size_t>(ids_[k]);
    if (id >= slot_of_id_.size()) slot_of_id_.resize(id + 1, -1);
    slot_of_id_[id] = static_cast<std::int32_t>(k);
  }
  if (!std::isfinite(config_.range_m)) return;
  grid_.rebuild(p_true_W_, std::max(config_.range_m, geometry::SpatialGrid::default_bucket_size(p_true_W_)));
  // Points in ring k lie at least (k − 1)·bucket away, so rings up to ceil(range / bucket) hold
  // every point strictly closer than the range.
  rings_ = static_cast<std::int64_t>(std::ceil(config_.range_m / grid_.bucket_size()));
}

void Radio::hand_over(std::uint32_t receiver_slot, const agent::Beacon& beacon, std::uint64_t number) {
  const agent::AgentId receiver = ids_[receiver_slot];
  // Each (sender, receiver, round) link is lost independently, by a draw that depends on nothing else.
  if (config_.loss > 0.0 &&
      uniform_from_keys(seed_, RandomPurpose::radio_loss, static_cast<std::uint64_t>(beacon.sender_id),
                        static_cast<std::uint64_t>(receiver), round_) < config_.loss)
    return;
  in_flight_.push_back(InFlight{beacon.sent_s + config_.latency_s, receiver, number});
}

void Radio::send(const agent::Beacon& beacon) {
  ++stats_.sent;
  const auto sender_id = static_cast<std::size_t>(beacon.sender_id);
  if (beacon.sender_id < 0 || sender_id >= slot_of_id_.size() || slot_of_id_[sender_id] < 0) return;
  const auto sender = static_cast<std::uint32_t>(slot_of_id_[sender_id]);
  if (!alive_[sender]) return;
  const std::uint64_t number = first_sent_ + sent_.size();
  sent_.push_back(beacon);
  if (!std::isfinite(config_.range_m)) {
    for (std::uint32_t r = 0; r < ids_.size(); ++r)
      if (alive_[r] && r != sender) hand_over(r, beacon, number);
    return;
  }
  const double range_sq = config_.range_m * config_.range_m;
  const Vec2& p = p_true_W_[sender];
  const std::int64_t column = grid_.column_of(p), row = grid_.row_of(p);
  // Grid order is fine: loss draws are keyed by the link, and the receiver's inbox sorts arrivals.
  for (std::int64_t ring = 0; ring <= rings_; ++ring)
    grid_.for_each_in_ring(column, row, ring, [&](std::uint32_t r, const Vec2& q) {
      if (r != sender && alive_[r] && (q - p).squaredNorm() < range_sq) hand_over(r, beacon, number);
    });
}

void Radio::deliver(double now_s, const Receiver& receive) {
  // A tolerance of a nanosecond keeps a beacon due exactly now from slipping to the next step.
  while (!in_flight_.empty() && in_flight_.front().due_s <= now_s + 1e-9) {
    const InFlight& f = in_flight_.front();
    receive(f.receiver, sent_[f.beacon - first_sent_]);
    ++stats_.delivered;
    in_flight_.pop_front();
  }
  // Beacons are numbered in send order and delivered in it: those before the next one due are done.
  const std::uint64_t waited_for = in_flight_.empty() ? first_sent_ + sent_.size() : in_flight_.front().beacon;
  for (; first_sent_ < waited_for; ++first_sent_) sent_.pop_front();
}

}  // namespace voroswarm::sim
