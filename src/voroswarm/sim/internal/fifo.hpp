#pragma once
// A first-in first-out queue on one vector that, once it has grown to the most it held at once,
// allocates nothing: popped slots are reclaimed by moving the live ones down when the vector is
// full. (std::deque allocates a block every few pushes, and one per push of a large element.)
#include <algorithm>
#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

namespace voroswarm::sim::internal {

template <class T>
class Fifo {
 public:
  bool empty() const { return head_ == items_.size(); }
  std::size_t size() const { return items_.size() - head_; }
  T& front() { return items_[head_]; }
  const T& front() const { return items_[head_]; }
  T& back() { return items_.back(); }
  const T& back() const { return items_.back(); }
  /// The k-th oldest, front() being 0.
  const T& operator[](std::size_t k) const { return items_[head_ + k]; }

  template <class... Args>
  T& emplace_back(Args&&... args) {
    if (head_ > 0 && items_.size() == items_.capacity()) {
      std::move(items_.begin() + static_cast<std::ptrdiff_t>(head_), items_.end(), items_.begin());
      items_.erase(items_.end() - static_cast<std::ptrdiff_t>(head_), items_.end());
      head_ = 0;
    }
    return items_.emplace_back(std::forward<Args>(args)...);
  }
  void push_back(T value) { emplace_back(std::move(value)); }

  void pop_front() {
    if (++head_ == items_.size()) {
      items_.clear();
      head_ = 0;
    }
  }

 private:
  std::vector<T> items_;
  std::size_t head_ = 0;
};

}  // namespace voroswarm::sim::internal
