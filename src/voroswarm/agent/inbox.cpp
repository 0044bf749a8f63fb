#include "voroswarm/agent/inbox.hpp"

#include <algorithm>

namespace voroswarm::agent {

void Inbox::refresh(double oldest_sent_s) {
  if (!arrived_.empty()) fold_in_arrived();
  std::erase_if(latest_, [&](const Beacon& b) { return b.sent_s < oldest_sent_s; });
}

// In place, so that a link costs the two buffers' entries and no third. A beacon from a sender
// already held replaces it when at least as new (found by binary search: most rounds bring the
// same senders again, and need no sort); senders heard for the first time are gathered at the
// front of arrived_, sorted, cut to each one's newest and merged into latest_ from the back.
void Inbox::fold_in_arrived() {
  const auto held_end = latest_.end();
  std::size_t fresh = 0;
  for (const Beacon& b : arrived_) {
    const auto at = std::lower_bound(latest_.begin(), held_end, b.sender_id,
                                     [](const Beacon& held, AgentId id) { return held.sender_id < id; });
    if (at != held_end && at->sender_id == b.sender_id) {
      if (b.sent_s >= at->sent_s) *at = b;
    } else {
      arrived_[fresh++] = b;
    }
  }
  if (fresh > 0) merge_fresh(fresh);
  arrived_.clear();
}

void Inbox::merge_fresh(std::size_t fresh) {
  std::sort(arrived_.begin(), arrived_.begin() + static_cast<std::ptrdiff_t>(fresh), [](const Beacon& a, const Beacon& b) {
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

}  // namespace voroswarm::agent
