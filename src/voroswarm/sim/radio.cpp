#include "voroswarm/sim/radio.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "voroswarm/sim/random.hpp"

namespace voroswarm::sim {

Radio::Radio(const scenario::RadioConfig& config, std::uint64_t seed) : config_(config), seed_(seed) { config_.validate(); }

// Rounds no beacon waits for any more go to spare_, whose storage the next rounds reuse: after
// the first rounds, placing antennas allocates nothing.
Radio::Round& Radio::fresh_round() {
  const std::uint64_t number = rounds_.empty() ? 1 : rounds_.back().number + 1;
  const std::uint64_t oldest_needed = in_flight_.empty() ? number : in_flight_.front().round;
  while (!rounds_.empty() && rounds_.front().number < oldest_needed) {
    spare_.push_back(std::move(rounds_.front()));
    rounds_.pop_front();
  }
  if (spare_.empty()) {
    rounds_.emplace_back();
  } else {
    rounds_.push_back(std::move(spare_.back()));
    spare_.pop_back();
  }
  rounds_.back().number = number;
  return rounds_.back();
}

void Radio::place_antennas(std::span<const agent::AgentId> ids, std::span<const Vec2> p_true_W,
                           std::span<const std::uint8_t> alive) {
  if (ids.size() != p_true_W.size() || ids.size() != alive.size())
    throw std::invalid_argument("Radio::place_antennas: ids, positions and alive flags differ in length");
  Round& r = fresh_round();
  r.ids.assign(ids.begin(), ids.end());
  r.p_true_W.assign(p_true_W.begin(), p_true_W.end());
  r.alive.assign(alive.begin(), alive.end());
  std::fill(slot_of_id_.begin(), slot_of_id_.end(), -1);
  for (std::size_t k = 0; k < r.ids.size(); ++k) {
    if (r.ids[k] < 0) throw std::invalid_argument("Radio::place_antennas: agent id " + std::to_string(r.ids[k]) + " is negative");
    const auto id = static_cast<std::size_t>(r.ids[k]);
    if (id >= slot_of_id_.size()) slot_of_id_.resize(id + 1, -1);
    slot_of_id_[id] = static_cast<std::int32_t>(k);
  }
  if (!std::isfinite(config_.range_m)) return;
  r.grid.rebuild(r.p_true_W, std::max(config_.range_m, geometry::SpatialGrid::default_bucket_size(r.p_true_W)));
  // Points in ring k lie at least (k − 1)·bucket away, so rings up to ceil(range / bucket) hold
  // every point strictly closer than the range.
  r.rings = static_cast<std::int64_t>(std::ceil(config_.range_m / r.grid.bucket_size()));
  double steps_m = 0.0;
  for (std::size_t k = 1; k < r.p_true_W.size(); ++k) steps_m += (r.p_true_W[k] - r.p_true_W[k - 1]).norm();
  r.in_slot_order = steps_m <= config_.range_m * static_cast<double>(r.p_true_W.size());
}

void Radio::send(const agent::Beacon& beacon) {
  ++stats_.sent;
  const auto sender_id = static_cast<std::size_t>(beacon.sender_id);
  if (rounds_.empty() || beacon.sender_id < 0 || sender_id >= slot_of_id_.size() || slot_of_id_[sender_id] < 0) return;
  const auto sender = static_cast<std::uint32_t>(slot_of_id_[sender_id]);
  if (!rounds_.back().alive[sender]) return;
  in_flight_.push_back(InFlight{beacon, beacon.sent_s + config_.latency_s, sender, rounds_.back().number});
}

template <class Hear>
void Radio::for_each_in_range(const Round& round, std::uint32_t at, std::vector<std::uint32_t>& scratch, Hear&& hear) const {
  if (!std::isfinite(config_.range_m)) {
    for (std::uint32_t k = 0; k < round.ids.size(); ++k)
      if (round.alive[k] && k != at) hear(k);
    return;
  }
  const double range_sq = config_.range_m * config_.range_m;
  const Vec2& p = round.p_true_W[at];
  const std::int64_t column = round.grid.column_of(p), row = round.grid.row_of(p);
  // Gathered first without a branch (about a third of the block is in range: a coin toss for a
  // branch predictor), every point written, the count advanced for those in range. Grid order is
  // fine: loss draws are keyed by the link, and an inbox's contents do not depend on the order.
  std::size_t count = 0;
  round.grid.for_each_row_of_block(column, row, round.rings, [&](std::span<const std::uint32_t> ids, std::span<const Vec2> points_W) {
    if (scratch.size() < count + ids.size()) scratch.resize(2 * (count + ids.size()));
    for (std::size_t k = 0; k < ids.size(); ++k) {
      scratch[count] = ids[k];
      const int in_range = (points_W[k] - p).squaredNorm() < range_sq, alive = round.alive[ids[k]] != 0, other = ids[k] != at;
      count += static_cast<std::size_t>(in_range & alive & other);
    }
  });
  for (std::size_t k = 0; k < count; ++k) hear(scratch[k]);
}

void Radio::deliver(double now_s, const Receiver& receive) {
  // A tolerance of a nanosecond keeps a beacon due exactly now from slipping to the next step.
  auto due = [&](const InFlight& f) { return f.due_s <= now_s + 1e-9; };
  while (!in_flight_.empty() && due(in_flight_.front())) {
    // The due beacons of one round go out receiver by receiver, so that each receiver's inbox is
    // written in one go; who hears what is the same as sender by sender (the range is symmetric,
    // the loss draw keyed by the link), and an inbox sorts what it is given.
    const std::uint64_t number = in_flight_.front().round;
    const Round& round = rounds_[number - rounds_.front().number];
    std::size_t count = 0;
    while (count < in_flight_.size() && in_flight_[count].round == number && due(in_flight_[count])) ++count;
    first_from_.assign(round.ids.size(), -1);
    next_from_.resize(count);
    for (std::size_t k = count; k-- > 0;) {
      std::int32_t& first = first_from_[in_flight_[k].sender_slot];
      next_from_[k] = first;
      first = static_cast<std::int32_t>(k);
    }
    // Receivers are independent (each writes its own inbox): shared out in chunks, with the
    // deliveries counted per chunk. Taken so that consecutive receivers hear mostly the same
    // senders and their beacons stay in cache: in slot order where consecutive slots are mostly
    // within range of each other (a team numbered along a curve, whose agents then also lie in
    // memory in the order they are visited), else in the grid's bucket order.
    const std::span<const std::uint32_t> bucket_order = std::isfinite(config_.range_m) && !round.in_slot_order
                                                            ? round.grid.indices_in_bucket_order()
                                                            : std::span<const std::uint32_t>();
    auto receiver_at = [&](std::size_t position) {
      return bucket_order.empty() ? static_cast<std::uint32_t>(position) : bucket_order[position];
    };
    std::atomic<std::uint64_t> delivered{0};
    constexpr std::size_t kReceiversPerChunk = 256;
    if (scratch_.size() < parallel::workers_of(pool_)) {
      scratch_.resize(parallel::workers_of(pool_));
      heard_.resize(scratch_.size());
    }
    parallel::for_each_chunk(pool_, round.ids.size(), kReceiversPerChunk, [&](std::size_t from, std::size_t to, std::size_t worker) {
      std::uint64_t handed = 0;
      for (std::size_t position = from; position < to; ++position) {
        const std::uint32_t r = receiver_at(position);
        if (!round.alive[r]) continue;
        const agent::AgentId receiver = round.ids[r];
        std::vector<const agent::Beacon*>& heard = heard_[worker];
        heard.clear();
        for_each_in_range(round, r, scratch_[worker], [&](std::uint32_t sender) {
          for (std::int32_t k = first_from_[sender]; k >= 0; k = next_from_[static_cast<std::size_t>(k)]) {
            const agent::Beacon& beacon = in_flight_[static_cast<std::size_t>(k)].beacon;
            // Each (sender, receiver, round) link is lost independently, by a draw that depends on nothing else.
            if (config_.loss > 0.0 &&
                uniform_from_keys(seed_, RandomPurpose::radio_loss, static_cast<std::uint64_t>(beacon.sender_id),
                                  static_cast<std::uint64_t>(receiver), number) < config_.loss)
              continue;
            heard.push_back(&beacon);
          }
        });
        if (heard.empty()) continue;
        receive(receiver, heard);
        handed += heard.size();
      }
      delivered.fetch_add(handed, std::memory_order_relaxed);
    });
    stats_.delivered += delivered.load(std::memory_order_relaxed);
    for (std::size_t k = 0; k < count; ++k) in_flight_.pop_front();
  }
}

}  // namespace voroswarm::sim
