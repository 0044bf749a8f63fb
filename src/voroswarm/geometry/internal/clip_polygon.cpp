#include "voroswarm/geometry/internal/clip_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace voroswarm::internal {

void ClipPolygon::reset(const ConvexPolygon& domain, double length_tolerance_m) {
  vertices_.assign(domain.vertices().begin(), domain.vertices().end());
  labels_.assign(domain.size(), kDomainEdge);
  tolerance_m_ = length_tolerance_m;
  farthest_valid_ = false;
}

bool ClipPolygon::clip_bisector(std::int32_t self_id, const Vec2& p_self, std::int32_t other_id,
                                const Vec2& p_other) {
  const Vec2 towards_other = p_other - p_self;
  if (towards_other.squaredNorm() > tolerance_m_ * tolerance_m_) {
    // Bisector half-plane (q − m)·(p_j − p_i) <= 0 with m the midpoint (eq. 2.1).
    return clip_half_plane(towards_other, towards_other.dot(0.5 * (p_self + p_other)), other_id);
  }
  // Coincident agents: a deterministic pseudo-random direction shared by both (it depends only on
  // the unordered id pair), oriented from the lower id to the higher.
  const auto lo = static_cast<std::uint64_t>(std::min(self_id, other_id));
  const auto hi = static_cast<std::uint64_t>(std::max(self_id, other_id));
  const std::uint64_t hash = (lo * 0x9E3779B97F4A7C15ull) ^ (hi + 0x632BE59BD9B4E019ull + (lo << 6));
  const double angle = static_cast<double>(hash % 1000003ull) * (2.0 * std::numbers::pi / 1000003.0);
  Vec2 direction(std::cos(angle), std::sin(angle));
  if (self_id > other_id) direction = -direction;
  return clip_half_plane(direction, direction.dot(p_self), other_id);
}

bool ClipPolygon::clip_half_plane(const Vec2& normal, double offset, std::int32_t label) {
  const std::size_t n = vertices_.size();
  // Scale-aware inside test: a vertex within tolerance of the line counts as inside, i.e.
  // outside means value > tolerance·|normal|, tested on squares (no square root per clip).
  const double slack_sq = tolerance_m_ * tolerance_m_ * normal.squaredNorm();
  values_.resize(n);
  outside_.resize(n);
  bool cuts = false;
  for (std::size_t k = 0; k < n; ++k) {
    const double value = normal.dot(vertices_[k]) - offset;
    values_[k] = value;
    outside_[k] = (value > 0.0) & (value * value > slack_sq);
    cuts |= outside_[k] != 0;
  }
  if (!cuts) return n != 0;  // most half-planes of a team step miss the polygon: nothing to copy

  // At most one vertex more than before; raw writes, merging a vertex that repeats the last one
  // (of two coincident vertices the first starts a zero-length piece: drop it, keep the label of
  // the piece that really leaves the point).
  next_vertices_.resize(n + 1);
  next_labels_.resize(n + 1);
  Vec2* out_vertex = next_vertices_.data();
  std::int32_t* out_label = next_labels_.data();
  std::size_t count = 0;
  const double tol_sq = tolerance_m_ * tolerance_m_;
  auto push = [&](const Vec2& v, std::int32_t piece_label) {
    if (count > 0 && (out_vertex[count - 1] - v).squaredNorm() <= tol_sq) --count;
    out_vertex[count] = v;
    out_label[count++] = piece_label;
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t k1 = k + 1 == n ? 0 : k + 1;
    const bool in_here = outside_[k] == 0;
    const bool in_next = outside_[k1] == 0;
    if (in_here) push(vertices_[k], labels_[k]);
    if (in_here != in_next) {
      // Clamped: with the slack, the exact crossing can sit a rounding error outside the edge.
      const double t = std::clamp(values_[k] / (values_[k] - values_[k1]), 0.0, 1.0);
      push(vertices_[k] + t * (vertices_[k1] - vertices_[k]), in_here ? label : labels_[k]);
    }
  }
  next_vertices_.resize(count);
  next_labels_.resize(count);
  close_loop(next_vertices_, next_labels_);
  std::swap(vertices_, next_vertices_);
  std::swap(labels_, next_labels_);
  if (vertices_.size() < 3) vertices_.clear();
  farthest_valid_ = false;
  return !vertices_.empty();
}

double ClipPolygon::max_distance_sq(const Vec2& c) const {
  if (farthest_valid_ && c == farthest_from_) return farthest_sq_;
  double farthest = 0.0;
  for (const Vec2& v : vertices_) farthest = std::max(farthest, (v - c).squaredNorm());
  farthest_valid_ = true;
  farthest_from_ = c;
  farthest_sq_ = farthest;
  return farthest;
}

void ClipPolygon::write_cell(const Vec2& c, double r, Cell& cell) const {
  cell.clear();
  cell.center_W = c;
  cell.radius_m = r;
  if (empty()) return;
  if (std::isfinite(r)) {
    emit_intersection_with_disk(c, r, cell);
  } else {
    emit(cell);
  }
}

void ClipPolygon::emit(Cell& cell) const {
  cell.vertices_W.assign(vertices_.begin(), vertices_.end());
  cell.labels.assign(labels_.begin(), labels_.end());
}

void ClipPolygon::emit_intersection_with_disk(const Vec2& c, double r, Cell& cell) const {
  const std::size_t n = vertices_.size();
  const double r_sq = r * r;
  const double min_chord = 1e-9 * r;  // shorter chords are tangencies: no area, ill-posed arcs
  auto inside = [&](const Vec2& v) { return (v - c).squaredNorm() <= r_sq; };
  // A crossing found from the quadratic is off the circle by up to √ε·r when the edge is nearly
  // tangent. Moved radially onto it, the arc's ends are the vertices the edges end at, so the
  // boundary closes to rounding (Green's-theorem moments integrate around it).
  auto on_circle = [&](const Vec2& v) {
    const Vec2 radial = v - c;
    const double length = radial.norm();
    return length > 0.0 ? Vec2(c + (r / length) * radial) : v;
  };

  bool in_here = inside(vertices_[0]);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = vertices_[k];
    const Vec2& b = vertices_[k + 1 == n ? 0 : k + 1];
    const bool in_next = inside(b);
    if (in_here) {
      cell.vertices_W.push_back(a);
      cell.labels.push_back(labels_[k]);
    }
    if (!(in_here && in_next)) {
      // |a + t d − c|² = r², solved in the cancellation-free form.
      const Vec2 d = b - a;
      const Vec2 f = a - c;
      const double qa = d.squaredNorm();
      const double qb = f.dot(d);
      const double qc = f.squaredNorm() - r_sq;
      const double raw_disc = qb * qb - qa * qc;
      const double disc = std::max(raw_disc, 0.0);
      const double root = -(qb + std::copysign(std::sqrt(disc), qb));
      double t0 = root != 0.0 ? qc / root : 0.0;
      double t1 = root / qa;
      if (t0 > t1) std::swap(t0, t1);
      if (in_here) {  // exit
        cell.vertices_W.push_back(on_circle(a + std::clamp(t1, 0.0, 1.0) * d));
        cell.labels.push_back(kArcPiece);
      } else if (in_next) {  // entry
        cell.vertices_W.push_back(on_circle(a + std::clamp(t0, 0.0, 1.0) * d));
        cell.labels.push_back(labels_[k]);
      } else if (raw_disc > 0.0 && t0 > 0.0 && t1 < 1.0 && (t1 - t0) * std::sqrt(qa) > min_chord) {  // chord
        cell.vertices_W.push_back(on_circle(a + t0 * d));
        cell.labels.push_back(labels_[k]);
        cell.vertices_W.push_back(on_circle(a + t1 * d));
        cell.labels.push_back(kArcPiece);
      }
    }
    in_here = in_next;
  }
  drop_repeated_vertices(cell.vertices_W, cell.labels);
  if (!cell.vertices_W.empty()) return;

  // The circle crosses no edge: the disk lies inside the polygon or misses it.
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 edge = vertices_[k + 1 == n ? 0 : k + 1] - vertices_[k];
    clearance = std::min(clearance, cross(edge, c - vertices_[k]) / edge.norm());
  }
  cell.full_disk = clearance >= r * (1.0 - 1e-9);
}

void ClipPolygon::drop_repeated_vertices(std::vector<Vec2>& v, std::vector<std::int32_t>& labels) const {
  // Of two coincident vertices the first starts a zero-length piece: drop it, keep the label of
  // the piece that really leaves the point (as clip_half_plane does while it clips).
  const double tol_sq = tolerance_m_ * tolerance_m_;
  std::size_t out = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec2& next = v[k + 1 == v.size() ? 0 : k + 1];
    if (k + 1 < v.size() && (v[k] - next).squaredNorm() <= tol_sq) continue;
    v[out] = v[k];
    labels[out] = labels[k];
    ++out;
  }
  v.resize(out);
  labels.resize(out);
  close_loop(v, labels);
}

void ClipPolygon::close_loop(std::vector<Vec2>& v, std::vector<std::int32_t>& labels) const {
  const double tol_sq = tolerance_m_ * tolerance_m_;
  while (v.size() > 1 && (v.back() - v.front()).squaredNorm() <= tol_sq) {
    v.pop_back();
    labels.pop_back();
  }
}

}  // namespace voroswarm::internal
