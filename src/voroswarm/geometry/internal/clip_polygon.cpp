#include "voroswarm/geometry/internal/clip_polygon.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

namespace voroswarm::geometry::internal {
namespace {

// Appends vertex v, which starts a piece labelled `label`, to vertices/labels[0, count). Of two
// coincident vertices the first would start a zero-length piece: v replaces it, keeping the label
// of the piece that really leaves the point.
inline void append_merged(Vec2* vertices, std::int32_t* labels, std::size_t& count, const Vec2& v,
                          std::int32_t label, double tol_sq) {
  if (count > 0 && (vertices[count - 1] - v).squaredNorm() <= tol_sq) --count;
  vertices[count] = v;
  labels[count++] = label;
}

// The same rule across the closing piece: drops trailing vertices that repeat the first.
std::size_t close_loop(const Vec2* vertices, std::size_t count, double tol_sq) {
  while (count > 1 && (vertices[count - 1] - vertices[0]).squaredNorm() <= tol_sq) --count;
  return count;
}

}  // namespace

void ClipPolygon::resize_buffers(std::size_t size) {
  for (auto* v : {&vertices_, &next_vertices_}) v->resize(size);
  for (auto* l : {&labels_, &next_labels_}) l->resize(size);
  values_.resize(size);
}

void ClipPolygon::load(const Cell& unlimited, double length_tolerance_m) {
  const std::size_t count = unlimited.vertices_W.size();
  reserve(count + 2);
  centre_W_ = unlimited.center_W;
  tolerance_m_ = length_tolerance_m;
  std::copy(unlimited.vertices_W.begin(), unlimited.vertices_W.end(), vertices_.begin());
  std::copy(unlimited.labels.begin(), unlimited.labels.end(), labels_.begin());
  size_ = count >= 3 ? count : 0;
  if (size_ > 0) vertices_[size_] = vertices_[0], labels_[size_] = labels_[0];
  measure_farthest();
}

void ClipPolygon::reset(const ConvexPolygon& domain, const Vec2& centre_W, double length_tolerance_m) {
  reserve(domain.size() + 2);
  centre_W_ = centre_W;
  tolerance_m_ = length_tolerance_m;
  // Merged at this tolerance like every later vertex, so no piece is ever shorter than it (the
  // clips copy runs of kept vertices without testing them again).
  const double tol_sq = tolerance_m_ * tolerance_m_;
  std::size_t count = 0;
  if (domain.shortest_edge_sq() > tol_sq) {  // nothing to merge (every real domain): a plain copy
    count = domain.size();
    std::copy(domain.vertices().begin(), domain.vertices().end(), vertices_.begin());
    std::fill_n(labels_.begin(), count, kDomainEdge);
  } else {
    for (const Vec2& v : domain.vertices()) append_merged(vertices_.data(), labels_.data(), count, v, kDomainEdge, tol_sq);
    count = close_loop(vertices_.data(), count, tol_sq);
  }
  vertices_[count] = vertices_[0];
  size_ = count >= 3 ? count : 0;
  measure_farthest();
}

void ClipPolygon::reset_square(double half_width, double length_tolerance) {
  reserve(6);
  centre_W_ = Vec2::Zero();
  tolerance_m_ = length_tolerance;
  const double h = half_width;
  vertices_[0] = {-h, -h};
  vertices_[1] = {h, -h};
  vertices_[2] = {h, h};
  vertices_[3] = {-h, h};
  vertices_[4] = vertices_[0];
  std::fill_n(labels_.begin(), 4, kDomainEdge);
  size_ = 4;
  measure_farthest();
}

namespace {

// A pseudo-random direction that depends only on the id (splitmix64 of it).
Vec2 id_direction(std::int32_t id) {
  std::uint64_t z = static_cast<std::uint64_t>(id) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const double angle = static_cast<double>(z >> 11) * (2.0 * std::numbers::pi / 9007199254740992.0);
  return Vec2(std::cos(angle), std::sin(angle));
}

}  // namespace

bool ClipPolygon::clip_bisector(std::int32_t self_id, const Vec2& p_self, std::int32_t other_id,
                                const Vec2& p_other) {
  const Vec2 towards_other = p_other - p_self;
  if (towards_other.squaredNorm() > tolerance_m_ * tolerance_m_) {
    // Bisector half-plane (q − m)·(p_j − p_i) <= 0 with m the midpoint (eq. 2.1).
    return clip_half_plane(towards_other, towards_other.dot(0.5 * (p_self + p_other)), other_id);
  }
  // Coincident agents have no bisector. Each id has a direction a(id) on the unit circle, and of
  // two coincident agents i keeps {q : (q − p)·(a_j − a_i) <= 0}. In every direction u the
  // winner is then the agent with the largest u·a, so any number of coincident agents tile the
  // plane around their point in wedges, the normal cones of the a's (pairwise rules that are
  // not of this form leave gaps for three or more).
  Vec2 normal = id_direction(other_id) - id_direction(self_id);
  if (normal.squaredNorm() < 1e-24) {  // two ids on one direction: order them by id instead
    normal = Vec2(std::cos(0.5), std::sin(0.5));
    if (self_id > other_id) normal = -normal;
  }
  return clip_half_plane(normal, normal.dot(p_self), other_id);
}

bool ClipPolygon::clip_half_plane(const Vec2& normal, double offset, std::int32_t label) {
  const std::size_t n = size_;
  if (n == 0) return false;
  reserve(n + 3);  // the clip adds at most one vertex, and the repeat of the first follows it
  // Scale-aware inside test: a vertex within tolerance of the line counts as inside.
  const double slack = tolerance_m_ * std::sqrt(normal.squaredNorm());
  const Vec2* v = vertices_.data();
  double* value = values_.data();
  // Bit k: vertex k is beyond the line. Beyond 64 vertices the bits alias, and the mask only says
  // whether anything is cut (then the clip goes edge by edge).
  std::uint64_t outside = 0;
  for (std::size_t k = 0; k < n; ++k) {
    value[k] = normal.dot(v[k]) - offset;
    outside |= std::uint64_t{value[k] > slack} << (k & 63);
  }
  if (outside == 0) return true;  // most half-planes of a team step miss the polygon
  value[n] = value[0];
  std::size_t count = 0;
  if (n > 64 || !clip_one_run(outside, label, count)) count = clip_every_edge(slack, label);
  count = close_loop(next_vertices_.data(), count, tolerance_m_ * tolerance_m_);
  next_vertices_[count] = next_vertices_[0];
  std::swap(vertices_, next_vertices_);
  std::swap(labels_, next_labels_);
  size_ = count >= 3 ? count : 0;
  measure_farthest();
  return size_ != 0;
}

Vec2 ClipPolygon::crossing(std::size_t k) const {
  // Clamped: with the slack, the exact crossing can sit a rounding error outside the edge.
  const double t = std::clamp(values_[k] / (values_[k] - values_[k + 1]), 0.0, 1.0);
  return vertices_[k] + t * (vertices_[k + 1] - vertices_[k]);
}

bool ClipPolygon::clip_one_run(std::uint64_t outside, std::int32_t label, std::size_t& count) {
  // The bits of a mask form one run [lo, hi] when it equals the run's own mask.
  auto one_run = [](std::uint64_t mask, std::size_t& lo, std::size_t& hi) {
    lo = static_cast<std::size_t>(std::countr_zero(mask));
    hi = 63 - static_cast<std::size_t>(std::countl_zero(mask));
    return mask == ((~std::uint64_t{0} >> (63 - hi)) & (~std::uint64_t{0} << lo));
  };
  const std::size_t n = size_;
  const std::uint64_t inside = ~outside & (~std::uint64_t{0} >> (64 - n));
  count = 0;
  if (inside == 0) return true;  // all beyond: empty
  const Vec2* v = vertices_.data();
  const std::int32_t* labels = labels_.data();
  Vec2* out_vertex = next_vertices_.data();
  std::int32_t* out_label = next_labels_.data();
  const double tol_sq = tolerance_m_ * tolerance_m_;
  auto append = [&](const Vec2& q, std::int32_t piece_label) {
    append_merged(out_vertex, out_label, count, q, piece_label, tol_sq);
  };
  // Vertices that were already apart (the last clip merged the rest) are copied without a test.
  auto copy = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k) {
      out_vertex[count] = v[k];
      out_label[count++] = labels[k];
    }
  };
  std::size_t lo = 0, hi = 0;
  // In the order Sutherland–Hodgman would write, starting from vertex 0.
  if ((outside & 1) == 0) {  // vertex 0 inside: the vertices lo … hi are cut off
    if (!one_run(outside, lo, hi)) return false;
    copy(0, lo);
    append(crossing(lo - 1), label);
    append(crossing(hi), labels[hi]);
    if (hi + 1 < n) {
      append(v[hi + 1], labels[hi + 1]);
      copy(hi + 2, n);
    }
  } else {  // vertex 0 beyond: the vertices lo … hi are kept
    if (!one_run(inside, lo, hi)) return false;
    append(crossing(lo - 1), labels[lo - 1]);
    append(v[lo], labels[lo]);
    copy(lo + 1, hi + 1);
    append(crossing(hi), label);
  }
  return true;
}

std::size_t ClipPolygon::clip_every_edge(double slack, std::int32_t label) {
  const std::size_t n = size_;
  const Vec2* v = vertices_.data();
  const double* value = values_.data();
  const std::int32_t* labels = labels_.data();
  Vec2* out_vertex = next_vertices_.data();
  std::int32_t* out_label = next_labels_.data();
  const double tol_sq = tolerance_m_ * tolerance_m_;
  std::size_t count = 0;
  bool in_here = value[0] <= slack;
  for (std::size_t k = 0; k < n; ++k) {
    const bool in_next = value[k + 1] <= slack;
    if (in_here) append_merged(out_vertex, out_label, count, v[k], labels[k], tol_sq);
    if (in_here != in_next) append_merged(out_vertex, out_label, count, crossing(k), in_here ? label : labels[k], tol_sq);
    in_here = in_next;
  }
  return count;
}

void ClipPolygon::measure_farthest() {
  double farthest = 0.0;
  for (std::size_t k = 0; k < size_; ++k) farthest = std::max(farthest, (vertices_[k] - centre_W_).squaredNorm());
  farthest_sq_ = farthest;
}

void ClipPolygon::write_cell(const Vec2& c, double r, Cell& cell) const {
  cell.clear();
  cell.center_W = c;
  cell.radius_m = r;
  if (empty()) return;
  // Every vertex within the disk (the usual limited cell: farthest_sq_ is measured from c): the
  // intersection is the polygon itself, whose consecutive vertices are already apart.
  const bool inside_disk = c == centre_W_ && farthest_sq_ <= r * r;
  if (std::isfinite(r) && !inside_disk) {
    emit_intersection_with_disk(c, r, cell);
  } else {
    cell.vertices_W.assign(vertices_.begin(), vertices_.begin() + static_cast<std::ptrdiff_t>(size_));
    cell.labels.assign(labels_.begin(), labels_.begin() + static_cast<std::ptrdiff_t>(size_));
  }
}

void ClipPolygon::emit_intersection_with_disk(const Vec2& c, double r, Cell& cell) const {
  const std::size_t n = size_;
  const double r_sq = r * r;
  const double min_chord = 1e-9 * r;  // shorter chords are tangencies: no area, ill-posed arcs
  const double tol_sq = tolerance_m_ * tolerance_m_;
  auto inside = [&](const Vec2& q) { return (q - c).squaredNorm() <= r_sq; };
  // A crossing found from the quadratic is off the circle by up to √ε·r when the edge is nearly
  // tangent. Moved radially onto it, the arc's ends are the vertices the edges end at, so the
  // boundary closes to rounding (Green's-theorem moments integrate around it). The factor
  // r/|q − c| = (1 + e)^(−1/2) with e = |q − c|²/r² − 1 ~ √ε is its series to e², exact to
  // rounding without a square root or a division; the exact form for |e| >= 1e-6 (none of 3.9
  // million crossings in random teams came above 1e-8).
  const double inverse_r_sq = 1.0 / r_sq;
  auto on_circle = [&](const Vec2& q) {
    const Vec2 radial = q - c;
    const double e = radial.squaredNorm() * inverse_r_sq - 1.0;
    if (std::abs(e) < 1e-6) return Vec2(c + (1.0 - e * (0.5 - 0.375 * e)) * radial);
    const double length = radial.norm();
    return length > 0.0 ? Vec2(c + (r / length) * radial) : q;
  };
  cell.vertices_W.resize(2 * n);  // at most two vertices per edge
  cell.labels.resize(2 * n);
  Vec2* out_vertex = cell.vertices_W.data();
  std::int32_t* out_label = cell.labels.data();
  std::size_t count = 0;
  auto append = [&](const Vec2& q, std::int32_t label) { append_merged(out_vertex, out_label, count, q, label, tol_sq); };
  auto root_over = [](double numerator, double root) { return root != 0.0 ? numerator / root : 0.0; };
  const Vec2* v = vertices_.data();
  bool in_here = inside(v[0]);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = v[k];
    const Vec2& b = v[k + 1];
    const bool in_next = inside(b);
    if (in_here) append(a, labels_[k]);
    if (!(in_here && in_next)) {
      // |a + t d − c|² = r², solved in the cancellation-free form.
      const Vec2 d = b - a;
      const Vec2 f = a - c;
      const double qa = d.squaredNorm();
      const double qb = f.dot(d);
      const double qc = f.squaredNorm() - r_sq;
      // qb² − qa·qc cancels when the disk is tiny against its distance to the edge's start (an
      // agent on an edge with r = 1e-7 of a 50 m domain lost its half disk). Lagrange's identity
      // gives the same value as qa·r² − (d × f)², free of that cancellation; it is used where
      // the first form would have lost more than a millionth.
      const double raw_disc = qa * r_sq < 1e-6 * qb * qb ? qa * r_sq - cross(d, f) * cross(d, f) : qb * qb - qa * qc;
      const double disc = std::max(raw_disc, 0.0);
      const double root = -(qb + std::copysign(std::sqrt(disc), qb));
      // The roots are qc/root and root/qa, the larger being root/qa when qb < 0 (then root > 0):
      // an exit or an entry needs one of them, one division.
      if (in_here) {  // exit: the larger root
        const double t1 = std::signbit(qb) ? root / qa : root_over(qc, root);
        append(on_circle(a + std::clamp(t1, 0.0, 1.0) * d), kArcPiece);
      } else if (in_next) {  // entry: the smaller root
        const double t0 = std::signbit(qb) ? root_over(qc, root) : root / qa;
        append(on_circle(a + std::clamp(t0, 0.0, 1.0) * d), labels_[k]);
      } else {
        double t0 = root_over(qc, root), t1 = root / qa;
        if (t0 > t1) std::swap(t0, t1);
        if (raw_disc > 0.0 && t0 > 0.0 && t1 < 1.0 && (t1 - t0) * std::sqrt(qa) > min_chord) {  // chord
          append(on_circle(a + t0 * d), labels_[k]);
          append(on_circle(a + t1 * d), kArcPiece);
        }
      }
    }
    in_here = in_next;
  }
  count = close_loop(out_vertex, count, tol_sq);
  cell.vertices_W.resize(count);
  cell.labels.resize(count);
  if (count > 0) return;

  // The circle crosses no edge: the disk lies inside the polygon or misses it.
  double clearance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 edge = v[k + 1] - v[k];
    clearance = std::min(clearance, cross(edge, c - v[k]) / edge.norm());
  }
  cell.full_disk = clearance >= r * (1.0 - 1e-9);
}

}  // namespace voroswarm::geometry::internal
