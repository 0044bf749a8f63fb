#include "voroswarm/agent/inbox.hpp"

#include <algorithm>
#include <iterator>

namespace voroswarm::agent {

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

}  // namespace voroswarm::agent
