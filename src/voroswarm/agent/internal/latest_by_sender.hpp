#pragma once
// The newest message of each sender, sorted by sender id, for any message with a sender_id and a
// sent_s. Messages may arrive in any order and at any time. A message from a sender already held
// is folded in as it arrives; senders heard for the first time, and senders gone quiet, are dealt
// with at refresh().
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "voroswarm/agent/internal/prefetch.hpp"

namespace voroswarm::agent::internal {

template <class Message>
class LatestBySender {
 public:
  /// Replaces the sender's held message when at least as new; a sender not held waits for the
  /// next refresh(). Allocates only while the buffers grow to their working size.
  void receive(const Message& message) {
    Message* held = held_slot(message.sender_id);
    if (held == nullptr)
      fresh_.push_back(message);
    else if (message.sent_s >= held->sent_s)
      *held = message;
  }

  /// Takes in the senders heard for the first time since the last call and forgets senders last
  /// heard before oldest_sent_s.
  void refresh(double oldest_sent_s) {
    prefetch_lines<Access::read>(std::span(latest_));  // every held message is read for the timeouts
    if (latest_.empty()) {  // nobody held (a first round): the new senders' buffer becomes the held one
      latest_.swap(fresh_);
      keep_newest_sorted(latest_);
    } else if (!fresh_.empty()) {
      merge_fresh();
    }
    std::erase_if(latest_, [&](const Message& m) { return m.sent_s < oldest_sent_s; });
    arrivals_ = 0;
  }

  /// The newest message of each sender held since the last refresh().
  std::span<const Message> latest() const { return latest_; }

 private:
  using Id = decltype(Message::sender_id);

  // Where sender `id` is held, or null. Most rounds bring the same senders in the same order as
  // the round before, so the k-th arrival since a refresh first tries the slot the k-th one took
  // last time: one load, independent of the other arrivals', where a binary search is a chain of
  // dependent loads that miss the cache together.
  Message* held_slot(Id id) {
    const std::size_t k = arrivals_++;
    if (k == 0) prefetch_held();
    if (k == hints_.size()) hints_.push_back(0);
    std::uint32_t& hint = hints_[k];
    if (hint < latest_.size() && latest_[hint].sender_id == id) return &latest_[hint];
    const auto at = std::lower_bound(latest_.begin(), latest_.end(), id, [](const Message& m, Id sender) { return m.sender_id < sender; });
    if (at == latest_.end() || at->sender_id != id) return nullptr;
    hint = static_cast<std::uint32_t>(at - latest_.begin());
    return &*at;
  }

  // A round's arrivals touch every held message in an order of their own: asked for all at once,
  // the cache lines come in together instead of one miss after another.
  void prefetch_held() const {
    prefetch_lines<Access::write>(std::span(latest_));
    prefetch_lines<Access::write>(std::span(hints_));
  }

  // Sorted by sender and cut to each sender's newest message.
  static void keep_newest_sorted(std::vector<Message>& messages) {
    std::sort(messages.begin(), messages.end(), [](const Message& a, const Message& b) {
      return a.sender_id != b.sender_id ? a.sender_id < b.sender_id : a.sent_s < b.sent_s;
    });
    std::size_t kept = 0;
    for (std::size_t k = 0; k < messages.size(); ++k)
      if (k + 1 == messages.size() || messages[k + 1].sender_id != messages[k].sender_id) messages[kept++] = messages[k];
    messages.resize(kept);
  }

  // In place, so that a link costs the two buffers' entries and no third: fresh_ cut to each
  // sender's newest and merged into latest_ from the back.
  void merge_fresh() {
    keep_newest_sorted(fresh_);
    std::size_t kept = fresh_.size();
    std::size_t out = latest_.size() + kept, from_latest = latest_.size();
    latest_.resize(out);
    while (kept > 0) {
      if (from_latest > 0 && latest_[from_latest - 1].sender_id > fresh_[kept - 1].sender_id)
        latest_[--out] = latest_[--from_latest];
      else
        latest_[--out] = fresh_[--kept];
    }
    fresh_.clear();
  }

  // fresh_ collects the senders not held; when nobody is held it is swapped in whole, so that a
  // team's first round leaves one buffer per drone, not two.
  std::vector<Message> latest_, fresh_;
  std::vector<std::uint32_t> hints_;  // per arrival since the last refresh: the slot it took the last time
  std::size_t arrivals_ = 0;
};

}  // namespace voroswarm::agent::internal
