#include "voroswarm/agent/inbox.hpp"

#include <algorithm>

namespace voroswarm::agent {

void Inbox::refresh(double oldest_sent_s) {
  if (!arrived_.empty()) fold_in_arrived();
  std::erase_if(latest_, [&](const Beacon& b) { return b.sent_s < oldest_sent_s; });
}

// In place, so that a link costs the two buffers' entries and no third: the newest arrival of
// each sender replaces what latest_ holds of it when at least as new; senders heard for the first
// time are gathered at the front of arrived_ and merged into latest_ from the back.
void Inbox::fold_in_arrived() {
  std::sort(arrived_.begin(), arrived_.end(), [](const Beacon& a, const Beacon& b) {
    return a.sender_id != b.sender_id ? a.sender_id < b.sender_id : a.sent_s < b.sent_s;
  });
  std::size_t fresh = 0, held = 0;
  for (std::size_t k = 0; k < arrived_.size(); ++k) {
    if (k + 1 < arrived_.size() && arrived_[k + 1].sender_id == arrived_[k].sender_id) continue;  // not its newest
    const Beacon& b = arrived_[k];
    while (held < latest_.size() && latest_[held].sender_id < b.sender_id) ++held;
    if (held < latest_.size() && latest_[held].sender_id == b.sender_id) {
      if (b.sent_s >= latest_[held].sent_s) latest_[held] = b;
    } else {
      arrived_[fresh++] = b;
    }
  }
  std::size_t out = latest_.size() + fresh, from_latest = latest_.size();
  latest_.resize(out);
  while (fresh > 0) {
    if (from_latest > 0 && latest_[from_latest - 1].sender_id > arrived_[fresh - 1].sender_id)
      latest_[--out] = latest_[--from_latest];
    else
      latest_[--out] = arrived_[--fresh];
  }
  arrived_.clear();
}

}  // namespace voroswarm::agent
