#pragma once
// The newest message of each sender, sorted by sender id, for any message with a sender_id and a
// sent_s. Messages may arrive in any order and at any time; they are folded in at refresh().
#include <algorithm>
#include <span>
#include <vector>

namespace voroswarm::agent::internal {

template <class Message>
class LatestBySender {
 public:
  void receive(const Message& message) { arrived_.push_back(message); }

  /// Folds in what arrived since the last call and forgets senders last heard before
  /// oldest_sent_s. Allocates only while the buffers grow to their working size.
  void refresh(double oldest_sent_s) {
    if (!arrived_.empty()) fold_in_arrived();
    std::erase_if(latest_, [&](const Message& m) { return m.sent_s < oldest_sent_s; });
  }

  /// The newest message of each sender as of the last refresh().
  std::span<const Message> latest() const { return latest_; }

 private:
  // In place, so that a link costs the two buffers' entries and no third. A message from a sender
  // already held replaces it when at least as new (found by binary search: most rounds bring the
  // same senders again, and need no sort); senders heard for the first time are gathered at the
  // front of arrived_, sorted, cut to each one's newest and merged into latest_ from the back.
  void fold_in_arrived() {
    const auto held_end = latest_.end();
    std::size_t fresh = 0;
    for (const Message& m : arrived_) {
      const auto at = std::lower_bound(latest_.begin(), held_end, m.sender_id,
                                       [](const Message& held, auto id) { return held.sender_id < id; });
      if (at != held_end && at->sender_id == m.sender_id) {
        if (m.sent_s >= at->sent_s) *at = m;
      } else {
        arrived_[fresh++] = m;
      }
    }
    if (fresh > 0) merge_fresh(fresh);
    arrived_.clear();
  }

  void merge_fresh(std::size_t fresh) {  // the first `fresh` of arrived_: senders not yet held
    std::sort(arrived_.begin(), arrived_.begin() + static_cast<std::ptrdiff_t>(fresh), [](const Message& a, const Message& b) {
      return a.sender_id != b.sender_id ? a.sender_id < b.sender_id : a.sent_s < b.sent_s;
    });
    std::size_t kept = 0;  // each sender's newest
    for (std::size_t k = 0; k < fresh; ++k)
      if (k + 1 == fresh || arrived_[k + 1].sender_id != arrived_[k].sender_id) arrived_[kept++] = arrived_[k];
    std::size_t out = latest_.size() + kept, from_latest = latest_.size();
    latest_.resize(out);
    while (kept > 0) {
      if (from_latest > 0 && latest_[from_latest - 1].sender_id > arrived_[kept - 1].sender_id)
        latest_[--out] = latest_[--from_latest];
      else
        latest_[--out] = arrived_[--kept];
    }
  }

  std::vector<Message> latest_, arrived_;
};

}  // namespace voroswarm::agent::internal
