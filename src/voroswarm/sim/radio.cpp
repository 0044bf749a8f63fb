#include "voroswarm/sim/radio.hpp"

#include <algorithm>
#include <cmath>

#include "voroswarm/geometry/spatial_grid.hpp"
#include "voroswarm/sim/random.hpp"

namespace voroswarm {

void Inbox::refresh(double oldest_sent_s) {
  if (arrived_.empty()) {
    std::erase_if(latest_, [&](const Beacon& b) { return b.sent_s < oldest_sent_s; });
    return;
  }
  auto by_sender_then_time = [](const Beacon& a, const Beacon& b) {
    return a.sender_id != b.sender_id ? a.sender_id < b.sender_id : a.sent_s < b.sent_s;
  };
  std::sort(arrived_.begin(), arrived_.end(), by_sender_then_time);
  merged_.clear();
  std::merge(latest_.begin(), latest_.end(), arrived_.begin(), arrived_.end(), std::back_inserter(merged_),
             by_sender_then_time);
  latest_.clear();
  for (std::size_t k = 0; k < merged_.size(); ++k) {
    const bool newest_of_sender = k + 1 == merged_.size() || merged_[k + 1].sender_id != merged_[k].sender_id;
    if (newest_of_sender && merged_[k].sent_s >= oldest_sent_s) latest_.push_back(merged_[k]);
  }
  arrived_.clear();
}

Radio::Radio(const RadioConfig& config, std::uint64_t seed) : config_(config), seed_(seed) {}

void Radio::hand_over(std::uint32_t receiver, const Beacon& beacon, std::span<Inbox> inboxes) {
  // Each (sender, receiver, round) link is lost independently, by a draw that depends on nothing else.
  if (config_.loss > 0.0 &&
      uniform_from_keys(seed_, RandomPurpose::radio_loss, static_cast<std::uint64_t>(beacon.sender_id), receiver, round_) <
          config_.loss)
    return;
  if (config_.latency_s > 0.0) {
    in_flight_.push_back(InFlight{beacon.sent_s + config_.latency_s, receiver, beacon});
  } else {
    inboxes[receiver].receive(beacon);
    ++delivered_;
  }
}

void Radio::send_to_all(const Beacon& beacon, std::span<const std::uint8_t> alive, std::span<Inbox> inboxes) {
  for (std::uint32_t r = 0; r < inboxes.size(); ++r)
    if (alive[r] && r != static_cast<std::uint32_t>(beacon.sender_id)) hand_over(r, beacon, inboxes);
}

void Radio::broadcast(std::span<const Beacon> beacons, std::span<const Vec2> p_true_W, std::span<const std::uint8_t> alive,
                      std::span<Inbox> inboxes) {
  ++round_;
  sent_ += beacons.size();
  if (!std::isfinite(config_.range_m)) {
    for (const Beacon& b : beacons) send_to_all(b, alive, inboxes);
    return;
  }
  const double range_sq = config_.range_m * config_.range_m;
  const SpatialGrid grid(p_true_W, std::max(config_.range_m, SpatialGrid::default_bucket_size(p_true_W)));
  // Points in ring k lie at least (k − 1)·bucket away, so rings up to ceil(range / bucket) hold
  // every point strictly closer than the range.
  const auto rings = static_cast<std::int64_t>(std::ceil(config_.range_m / grid.bucket_size()));
  for (const Beacon& b : beacons) {
    const auto sender = static_cast<std::uint32_t>(b.sender_id);
    const Vec2& p = p_true_W[sender];
    const std::int64_t column = grid.column_of(p), row = grid.row_of(p);
    // Grid order is fine: loss draws are keyed by the link, and Inbox::refresh() sorts arrivals.
    for (std::int64_t ring = 0; ring <= rings; ++ring)
      grid.for_each_in_ring(column, row, ring, [&](std::uint32_t r, const Vec2& q) {
        if (r != sender && alive[r] && (q - p).squaredNorm() < range_sq) hand_over(r, b, inboxes);
      });
  }
}

void Radio::deliver(double now_s, std::span<Inbox> inboxes) {
  // A tolerance of a nanosecond keeps a beacon due exactly now from slipping to the next step.
  while (!in_flight_.empty() && in_flight_.front().due_s <= now_s + 1e-9) {
    const InFlight& f = in_flight_.front();
    inboxes[f.receiver].receive(f.beacon);
    ++delivered_;
    in_flight_.pop_front();
  }
}

}  // namespace voroswarm
