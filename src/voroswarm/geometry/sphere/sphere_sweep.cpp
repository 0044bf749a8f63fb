#include "voroswarm/geometry/sphere/sphere_sweep.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <memory>
#include <numbers>

namespace voroswarm::geometry::sphere {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Longitudes are pseudo-angles: the sweep only compares them and buckets them, so a monotone
// stand-in for atan2(y, x) does, one unit per quadrant counter-clockwise from +x, in [0, 4).
constexpr double kFullTurn = 4.0;

double wrapped(double a) {  // to [0, 4)
  while (a < 0.0) a += kFullTurn;
  while (a >= kFullTurn) a -= kFullTurn;
  return a;
}

double pseudo_longitude(double x, double y) {
  if (x == 0.0 && y == 0.0) return 0.0;
  if (y >= 0.0) return x >= 0.0 ? y / (x + y) : 1.0 - x / (y - x);
  return wrapped(x < 0.0 ? 2.0 - y / (-x - y) : 3.0 + x / (x - y));
}

// A site as given (the difference of two close sites is exact there, and turning them would round
// it), with its polar angle from the sweep frame's north pole [rad] and its pseudo-longitude.
struct SweepSite {
  Vec3 p;
  double theta, lon;
  std::int32_t index;  // into the caller's sites
};

// A fixed rotation by generic Euler angles: symmetric inputs (a site at a pole, rings of latitude,
// a grid of longitudes) meet neither the poles nor exact ties of latitude in the sweep's frame.
Eigen::Matrix3d sweep_frame() {
  return (Eigen::AngleAxisd(0.9831, Vec3::UnitZ()) * Eigen::AngleAxisd(0.6172, Vec3::UnitX()) * Eigen::AngleAxisd(2.4473, Vec3::UnitZ()))
      .toRotationMatrix();
}

// The polar angle from the sweep frame's north pole of a unit vector in that frame.
double polar_angle(const Vec3& turned) { return std::atan2(std::sqrt(turned.x() * turned.x() + turned.y() * turned.y()), turned.z()); }

// θ_v + d(v, p), the polar angle of v (turned: v in the sweep's frame) and v's distance to p, in
// one atan2: the argument of (cos θ_v + i sin θ_v)(cos d + i sin d). Both are in [0, π], so the
// sum is in [0, 2π]: an argument below zero is the sum past π, and one below π/2 with either part
// past π/2 a sum at 2π rounded past it.
double polar_angle_plus_distance(const Vec3& turned, const Vec3& v, const Vec3& p) {
  const double sin_v = std::sqrt(turned.x() * turned.x() + turned.y() * turned.y()), cos_v = turned.z();
  const double sin_d = v.cross(p).norm(), cos_d = v.dot(p);
  const double sum = std::atan2(sin_v * cos_d + cos_v * sin_d, cos_v * cos_d - sin_v * sin_d);
  if (sum < 0.0) return sum + kTwoPi;
  return sum < 0.5 * std::numbers::pi && (cos_v < 0.0 || cos_d < 0.0) ? sum + kTwoPi : sum;
}

SweepSite sweep_site(const Vec3& given, const Eigen::Matrix3d& turn, std::int32_t index) {
  const Vec3 p = turn * given;
  return {given, polar_angle(p), pseudo_longitude(p.x(), p.y()), index};
}

// The pseudo-longitude of the breakpoint where a's arc (to the west) meets b's (to the east) with the
// sweep at the polar angle of site s. Along a meridian the beach point of site p lies at the polar
// angle θ with cot θ = (sin θ_s − sin θ_p cos(λ − λ_p)) / (cos θ_p − cos θ_s), the arc in front
// being the one farthest from the pole. With d_p = cos θ_p − cos θ_s the two arcs meet where
// A cos λ + B sin λ = C, (A, B) = d_a b_xy − d_b a_xy, C = (d_a − d_b) sin θ_s, and a gives way to
// b where their difference rises through zero: λ = arg(A + iB) − arg(C + i√(A² + B² − C²)). The
// discriminant is d_a d_b |a − b|² exactly, and every difference is taken on the sites as given
// (then turned), so two close sites keep their digits where acos(C / √(A² + B²)) would lose half.
double breakpoint(const SweepSite& a, const SweepSite& b, const SweepSite& s, double sin_s, const Eigen::Matrix3d& turn) {
  const Vec3 ab = b.p - a.p, ab_turned = turn * ab;
  const double da = std::max(0.0, turn.row(2).dot(a.p - s.p)), db = std::max(0.0, da + ab_turned.z());
  const double ax = turn.row(0).dot(a.p), ay = turn.row(1).dot(a.p);
  const double A = da * ab_turned.x() - ab_turned.z() * ax, B = da * ab_turned.y() - ab_turned.z() * ay;
  if (A == 0.0 && B == 0.0) return a.lon;  // both on the sweep circle at once
  const double C = -ab_turned.z() * sin_s, D = std::sqrt(da * db) * ab.norm();
  if (C == 0.0 && D == 0.0) return pseudo_longitude(A, B);
  return pseudo_longitude(A * C + B * D, B * C - A * D);  // arg((A + iB)(C − iD))
}

// The sites are taken as directions. A site is a rounding δ off the unit sphere, so a difference
// b − a tilts out of the bisector of the directions by δ/|b − a|: nothing against far sites, but
// the whole offset of a vertex near sites 10⁻⁸ apart.

// â − b̂, the normal of the great circle bisecting the directions of a and b, from their
// difference: (a − b)/|a| − b (|a| − |b|)/(|a||b|), with |a| − |b| = (a − b)·(a + b)/(|a| + |b|).
Vec3 bisector_normal(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  const Vec3 d = a - b;
  return d / na - b * (d.dot(a + b) / (na * nb * (na + nb)));
}

// (b − a) × (c − a), the same for each rotation of (a, b, c), taken at the corner opposite the
// longest side: its two differences are then the short sides, which keep their digits, where
// two long, nearly parallel ones (a site and a close pair) would cancel. With a side shorter
// than 10⁻⁴ (`close`), each difference is the bisector normal of the directions.
Vec3 circumcentre_normal(const Vec3& a, const Vec3& b, const Vec3& c, double ab, double bc, double ca, bool close) {
  const auto diff = [close](const Vec3& x, const Vec3& y) { return close ? bisector_normal(x, y) : Vec3(x - y); };
  if (ab >= bc && ab >= ca) return diff(a, c).cross(diff(b, c));
  if (bc >= ca) return diff(b, a).cross(diff(c, a));
  return diff(c, b).cross(diff(a, b));
}

// Sides (squared) below which the plane formula loses a vertex's digits to the sites' rounding.
constexpr double kCloseSites = 1e-8;

// The circumcentre of three sites, on the side of the sphere from which they stand
// counter-clockwise (zero when they are collinear). Where all three are close (the centre about
// as close), it is solved in the plane tangent at c, x = n + t: the bisector of a and b is
// t·(a − b) = (|a − n|² − |b − n|²) / 2, whose terms are differences and chords, exact to second
// order in the sites' rounding.
Vec3 circumcentre(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  if (std::max({ab, bc, ca}) >= kCloseSites)
    return circumcentre_normal(a, b, c, ab, bc, ca, std::min({ab, bc, ca}) < kCloseSites).normalized();
  const Vec3 n = c.normalized(), e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  const Vec3 da = a - n, db = b - n, dc = c - n;
  const Vec3 row1 = da - db, row2 = db - dc;  // (a − b) and (b − c) in the plane's axes below
  const double m11 = e1.dot(row1), m12 = e2.dot(row1), m21 = e1.dot(row2), m22 = e2.dot(row2);
  const double r1 = 0.5 * (da.squaredNorm() - db.squaredNorm()), r2 = 0.5 * (db.squaredNorm() - dc.squaredNorm());
  const double det = m11 * m22 - m12 * m21;  // n · ((b − a) × (c − a)): the orientation seen from n
  if (det == 0.0) return Vec3::Zero();
  const Vec3 v = (n + ((r1 * m22 - r2 * m12) / det) * e1 + ((m11 * r2 - m21 * r1) / det) * e2).normalized();
  return det > 0.0 ? v : Vec3(-v);
}

// What a lazy event's bound keeps clear of the rounding of its circumcentre [rad].
constexpr double kBoundMargin = 1e-6;

struct Arc {
  std::int32_t site, prev, next;
  std::int32_t slot = -1;  // its circle event's place in the queue, or none
  bool alive = true;
};

struct Event {
  double time;
  std::int32_t arc;
  bool exact;  // or a lower bound of the time, the event to be computed when it comes up
  bool operator<(const Event& o) const { return time < o.time || (time == o.time && arc < o.arc); }
};

// The pending circle events, at most one per arc, in a binary heap whose arcs know their place:
// an arc's event is moved when its neighbours change and removed when it dies, so the queue holds
// the beach line's events only (about √n arcs for spread sites) and stays in cache, where a queue
// of every event ever computed would hold O(n) stale ones.
class EventQueue {
 public:
  explicit EventQueue(std::vector<Arc>& arcs) : arcs_(arcs) {}
  bool empty() const { return heap_.empty(); }
  const Event& top() const { return heap_.front(); }

  void schedule(std::int32_t arc, double time, bool exact) {
    std::int32_t k = arcs_[arc].slot;
    if (k < 0) {
      k = static_cast<std::int32_t>(heap_.size());
      heap_.push_back({time, arc, exact});
      up(k);
    } else {
      const bool sooner = time < heap_[k].time;
      heap_[k].time = time, heap_[k].exact = exact;
      sooner ? up(k) : down(k);
    }
  }

  void cancel(std::int32_t arc) {
    const std::int32_t k = arcs_[arc].slot;
    if (k < 0) return;
    arcs_[arc].slot = -1;
    const Event last = heap_.back();
    heap_.pop_back();
    if (k == static_cast<std::int32_t>(heap_.size())) return;
    heap_[k] = last;
    up(k), down(arcs_[last.arc].slot);
  }

 private:
  void place(std::int32_t k, const Event& e) { heap_[k] = e, arcs_[e.arc].slot = k; }
  void up(std::int32_t k) {
    const Event e = heap_[k];
    for (; k > 0 && e < heap_[(k - 1) / 2]; k = (k - 1) / 2) place(k, heap_[(k - 1) / 2]);
    place(k, e);
  }
  void down(std::int32_t k) {
    const Event e = heap_[k];
    const auto n = static_cast<std::int32_t>(heap_.size());
    for (std::int32_t c; (c = 2 * k + 1) < n; k = c) {
      if (c + 1 < n && heap_[c + 1] < heap_[c]) ++c;
      if (!(heap_[c] < e)) break;
      place(k, heap_[c]);
    }
    place(k, e);
  }

  std::vector<Arc>& arcs_;
  std::vector<Event> heap_;
};

// The triangles' corners are the sites' indices as given, or their positions in the sorted sites
// (`sorted_order`).
class Sweep {
 public:
  Sweep(const std::vector<SweepSite>& sites, const Eigen::Matrix3d& turn, std::vector<std::array<std::int32_t, 3>>& triangles, bool sorted_order)
      : sites_(sites), turn_(turn), out_(triangles), sorted_order_(sorted_order), events_(arcs_) {
    arcs_.reserve(2 * sites_.size());
  }

  void run() {
    std::size_t next_site = 0;
    while (next_site < sites_.size() || !events_.empty()) {
      if (next_site < sites_.size() && (events_.empty() || sites_[next_site].theta <= events_.top().time)) {
        site_event(static_cast<std::int32_t>(next_site++));
      } else {
        const Event e = events_.top();
        if (!e.exact) {
          check(e.arc, false);
          continue;
        }
        events_.cancel(e.arc);
        circle_event(e);
      }
    }
  }

 private:
  std::int32_t new_arc(std::int32_t site, std::int32_t prev, std::int32_t next) {
    arcs_.push_back(Arc{site, prev, next});
    ++alive_;
    return static_cast<std::int32_t>(arcs_.size() - 1);
  }

  std::size_t sector(double lon) const {
    return std::min(hints_.size() - 1, static_cast<std::size_t>(lon * (static_cast<double>(hints_.size()) / kFullTurn)));
  }

  double left_breakpoint(std::int32_t arc) const { return breakpoint(sites_[arcs_[arcs_[arc].prev].site], sites_[arcs_[arc].site], *sweep_, sweep_sin_, turn_); }

  // The arc in front at longitude lon: from the sector's hint (or the arc that took a dead one's
  // place), along the beach line the shorter way. Each breakpoint passed is compared with lon as
  // a distance from where the walk started, never an arc's own span: an arc about to vanish may
  // have its two breakpoints a rounding out of order, and its span would then wrap to all but 2π.
  std::int32_t arc_at(double lon) {
    std::int32_t a = hints_[sector(lon)];
    while (!arcs_[a].alive) a = arcs_[a].next;
    if (arcs_[a].next == a) return a;
    const std::int32_t start = a;
    const double west = left_breakpoint(a), east = left_breakpoint(arcs_[a].next);
    if (wrapped(lon - east) <= wrapped(west - lon)) {  // eastward, to the first east end past lon
      const double ahead = wrapped(lon - west);        // (the arc before the start ends a full turn on)
      for (double end = east; wrapped(end - west) < ahead && arcs_[a].next != start;) a = arcs_[a].next, end = left_breakpoint(arcs_[a].next);
    } else {  // westward, to the first west end past lon
      const double behind = wrapped(east - lon);
      for (double end = west; wrapped(east - end) < behind && arcs_[a].prev != start;) a = arcs_[a].prev, end = left_breakpoint(a);
    }
    return a;
  }

  // One hint per sector, the arc in front at its start; as many sectors as about twice the arcs.
  void rehint(std::int32_t any) {
    hints_.assign(std::max<std::size_t>(64, std::bit_ceil(2 * alive_)), any);
    std::int32_t a = any;
    do {
      const double west = left_breakpoint(a), east = left_breakpoint(arcs_[a].next);
      for (std::size_t k = sector(west), last = sector(east);; k = (k + 1) % hints_.size()) {
        hints_[k] = a;
        if (k == last) break;
      }
      a = arcs_[a].next;
    } while (a != any);
  }

  void site_event(std::int32_t s) {
    const SweepSite& site = sites_[s];
    const Vec3 turned = turn_ * site.p;
    now_ = std::max(now_, site.theta), sweep_ = &site, sweep_sin_ = std::sqrt(turned.x() * turned.x() + turned.y() * turned.y());
    if (arcs_.empty()) {
      hints_.assign(64, new_arc(s, 0, 0));
      return;
    }
    const std::int32_t h = arc_at(site.lon);
    std::int32_t added;
    if (arcs_[h].next == h) {  // the first arc, a closed curve: it and the new one share it
      added = new_arc(s, h, h);
      arcs_[h].prev = arcs_[h].next = added;
      check(h);
    } else {  // h split in two around the new arc
      const std::int32_t east = arcs_[h].next;
      added = new_arc(s, h, -1);
      const std::int32_t rest = new_arc(arcs_[h].site, added, east);
      arcs_[added].next = rest;
      arcs_[h].next = added, arcs_[east].prev = rest;
      check(h), check(rest);
    }
    if (alive_ > hints_.size()) rehint(added);
    else hints_[sector(site.lon)] = added;
  }

  void circle_event(const Event& e) {
    now_ = std::max(now_, e.time);
    Arc& gone = arcs_[e.arc];
    const std::int32_t west = gone.prev, east = gone.next;
    // The beach line runs west to east, so its three sites stand clockwise around the vertex.
    const std::int32_t a = arcs_[west].site, b = arcs_[east].site, c = gone.site;
    out_.push_back(sorted_order_ ? std::array{a, b, c} : std::array{sites_[a].index, sites_[b].index, sites_[c].index});
    gone.alive = false;  // its `next` stays: a hint to it leads on to the arc that took its place
    --alive_;
    arcs_[west].next = east, arcs_[east].prev = west;
    check(west), check(east);
  }

  // The circle event of the arc b between its neighbours, where their breakpoints meet: at the
  // circumcentre v around which the three sites stand clockwise seen from outside, when the sweep
  // is as far past v as they are from it (θ_v + r, beyond π on the second pass).
  //
  // Most triples stand the other way about their near centre −v (their breakpoints part), and
  // the event is far ahead: θ_v + r = 2π − θ_{−v} − r_near, where θ_{−v} ≤ θ_a + r_near ≤ now +
  // r_near (the circle's sites have been swept) and r_near = 2 asin(|v + a| / 2) ≤ π |v + a| / 2.
  // Such an event (`lazy`) waits with that bound, and its time is computed only if the arc lives
  // until the bound comes up.
  void check(std::int32_t b, bool lazy = true) {
    const Arc& arc = arcs_[b];
    const std::int32_t sa = arcs_[arc.prev].site, sb = arc.site, sc = arcs_[arc.next].site;
    if (sa == sb || sb == sc || sa == sc) return events_.cancel(b);
    const Vec3 &pa = sites_[sa].p, &pb = sites_[sb].p, &pc = sites_[sc].p;
    const Vec3 v = circumcentre(pa, pc, pb);
    if (!(v.squaredNorm() > 0.0)) return events_.cancel(b);
    const double bound = kTwoPi - now_ - std::numbers::pi * (v + pa).norm() - kBoundMargin;
    if (lazy && bound > now_ + kBoundMargin) return events_.schedule(b, bound, false);
    // The radius to the farthest of the three: the sites' rounding off the sphere makes the three
    // differ by ε over the circle's size, and this one keeps the event no earlier than any of the
    // three sites' own site events (the triangle inequality), so none is judged past.
    const double ra = (v - pa).squaredNorm(), rb = (v - pb).squaredNorm(), rc = (v - pc).squaredNorm();
    const double time = polar_angle_plus_distance(turn_ * v, v, ra >= rb && ra >= rc ? pa : rb >= rc ? pb : pc);
    // A consecutive triple's event lies ahead of the sweep (on every input the robustness run
    // passes, none is computed more than 2·10⁻⁹ before it); one computed before it (a site on a
    // breakpoint, co-circular sites, a cluster's rounding) is the present.
    events_.schedule(b, std::max(time, now_), true);
  }

  const std::vector<SweepSite>& sites_;
  const Eigen::Matrix3d& turn_;
  std::vector<std::array<std::int32_t, 3>>& out_;
  bool sorted_order_;
  std::vector<Arc> arcs_;
  std::vector<std::int32_t> hints_;
  EventQueue events_;
  std::size_t alive_ = 0;
  double now_ = 0.0;
  const SweepSite* sweep_ = nullptr;  // the site the sweep stands at
  double sweep_sin_ = 0.0;             // |its turned xy|: the sine of its polar angle
};

// The sites in the sweep's frame, by polar angle, without those coinciding with an earlier one.
std::vector<SweepSite> sorted_sites(std::span<const Vec3> sites, const Eigen::Matrix3d& turn) {
  std::vector<SweepSite> s;
  s.reserve(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) s.push_back(sweep_site(sites[i], turn, static_cast<std::int32_t>(i)));
  std::sort(s.begin(), s.end(), [](const SweepSite& a, const SweepSite& b) {
    return a.theta < b.theta || (a.theta == b.theta && (a.lon < b.lon || (a.lon == b.lon && a.index < b.index)));
  });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    bool twin = false;  // a coincident site is at most a chord away in polar angle
    for (std::size_t j = kept; j-- > 0 && s[i].theta - s[j].theta <= 2.0 * kCoincidentChord && !twin;)
      twin = (s[i].p - s[j].p).norm() < kCoincidentChord;
    if (!twin) s[kept++] = s[i];
  }
  s.resize(kept);
  return s;
}

// Its triangles make a site's corners: each a circumcentre, a vertex of the site's cell.
struct Corner {
  std::int32_t from, to;  // the triangle (i, from, to), counter-clockwise
  std::int32_t triangle;  // whose circumcentre it is
};

// The corners in order around the site, following the triangles' shared sides; false where the
// fan is no simple cycle (co-circular sites, a diagonal shared by four triangles of one centre).
bool fan_order(std::span<const Corner> corners, std::vector<std::uint32_t>& order) {
  order.clear();
  std::uint32_t at = 0;
  while (order.size() < corners.size()) {
    order.push_back(at);
    std::uint32_t next = 0, matches = 0;
    for (std::uint32_t k = 0; k < corners.size(); ++k)
      if (corners[k].from == corners[at].to) next = k, ++matches;
    if (matches != 1) return false;
    if (next == 0) return order.size() == corners.size();
    at = next;
  }
  return false;
}

// The polygon through the centres in fan order; the side from one to the next runs along the
// bisector of the site and the corner's `to` neighbour, counter-clockwise about n = p_i − p_to, and
// one longer than 90° gets points along it, so that each piece is the shorter arc. Centres a
// rounding apart are one.
void polygon_through(const Vec3& site, std::span<const Vec3> sites, std::span<const Corner> corners, std::span<const Vec3> centres,
                     std::span<const std::uint32_t> order, SphericalPolygon& polygon) {
  polygon.vertices.clear();
  polygon.vertices.reserve(order.size() + 2);
  for (std::size_t j = 0; j < order.size(); ++j) {
    const Vec3 &u = centres[corners[order[j]].triangle], &w = centres[corners[order[(j + 1) % order.size()]].triangle];
    const Vec3& q = sites[static_cast<std::size_t>(corners[order[j]].to)];
    const Vec3 n = (site - q).squaredNorm() < kCloseSites ? bisector_normal(site, q) : Vec3(site - q);
    const double sin_turn = n.dot(u.cross(w)), cos_turn = u.dot(w);  // times |n|
    const bool one_centre = (u - w).squaredNorm() <= 1e-24;
    if (cos_turn > 0.0 && sin_turn >= 0.0) {  // the usual side, shorter than 90°
      if (!one_centre) polygon.vertices.push_back(u);
      continue;
    }
    double turn = std::atan2(sin_turn, cos_turn * n.norm());
    if (turn < 0.0) turn = turn < -0.5 ? turn + kTwoPi : 0.0;  // only a rounding of 0 goes backwards
    if (one_centre && turn <= 1.0) continue;
    polygon.vertices.push_back(u);
    const int pieces = static_cast<int>(std::ceil(turn / (0.5 * std::numbers::pi)));
    if (pieces < 2) continue;
    // The points along it on the great circle through u and w, as the neighbour on the other
    // side puts its own (u × w is exact to the sign between the two); about the bisector's
    // normal where u and w are nearly antipodal or farther apart.
    const Vec3 unit_n = n.normalized();
    const Vec3 axis = (turn < 0.9 * std::numbers::pi ? u.cross(w) : Vec3(unit_n - unit_n.dot(u) * u)).normalized();
    for (int k = 1; k < pieces; ++k) {
      const double a = turn * k / pieces;
      polygon.vertices.push_back((std::cos(a) * u + std::sin(a) * axis.cross(u)).normalized());
    }
  }
}

// Each vertex to the left of the side before it, or on it within rounding. A side a few ulps
// long between the centres of a tight cluster's triangles may point anywhere (each centre carries
// the sites' rounding off the sphere, ε over the triangles' size) and fail this.
bool convex(const SphericalPolygon& polygon) {
  const std::vector<Vec3>& v = polygon.vertices;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec3 side = v[k].cross(v[(k + 1) % v.size()]);
    const double left = v[(k + 2) % v.size()].dot(side);
    if (left < 0.0 && left * left > 1e-24 * side.squaredNorm()) return false;
  }
  return true;
}

}  // namespace

void sweep_sphere_cells(std::span<const Vec3> sites, std::vector<SphericalCell>& cells) {
  cells.resize(sites.size());  // each keeps its vertices' storage from an earlier call
  for (std::size_t i = 0; i < sites.size(); ++i) cells[i].site = sites[i], cells[i].whole_sphere = false, cells[i].polygon.vertices.clear();
  const Eigen::Matrix3d turn = sweep_frame();
  const std::vector<SweepSite> distinct = sorted_sites(sites, turn);
  if (distinct.size() == 1) cells[static_cast<std::size_t>(distinct[0].index)].whole_sphere = true;
  if (distinct.size() == 2) {
    const auto a = static_cast<std::size_t>(distinct[0].index), b = static_cast<std::size_t>(distinct[1].index);
    cells[a].polygon = SphericalPolygon::hemisphere(sites[a] - sites[b]);
    cells[b].polygon = SphericalPolygon::hemisphere(sites[b] - sites[a]);
  }
  if (distinct.size() < 3) return;
  std::vector<std::array<std::int32_t, 3>> triangles;  // of positions in `distinct`
  triangles.reserve(2 * distinct.size());
  Sweep(distinct, turn, triangles, true).run();
  // Everything below in sweep order, where a site's triangles lie near each other in memory.
  const std::size_t m = distinct.size();
  std::vector<Vec3> points(m);
  for (std::size_t k = 0; k < m; ++k) points[k] = distinct[k].p;
  // The corners of each site's cell, grouped by site.
  std::vector<std::uint32_t> start(m + 1, 0);
  for (const auto& t : triangles)
    for (const std::int32_t v : t) ++start[static_cast<std::size_t>(v) + 1];
  for (std::size_t k = 0; k < m; ++k) start[k + 1] += start[k];
  const auto corners = std::make_unique_for_overwrite<Corner[]>(start.back());
  std::vector<std::uint32_t> filled(start.begin(), start.end() - 1);
  std::vector<Vec3> centres(triangles.size());
  for (std::size_t k = 0; k < triangles.size(); ++k) {
    const auto& t = triangles[k];
    centres[k] = circumcentre(points[static_cast<std::size_t>(t[0])], points[static_cast<std::size_t>(t[1])], points[static_cast<std::size_t>(t[2])]);
    for (int j = 0; j < 3; ++j)
      corners[filled[static_cast<std::size_t>(t[j])]++] = Corner{t[(j + 1) % 3], t[(j + 2) % 3], static_cast<std::int32_t>(k)};
  }
  std::vector<std::uint32_t> order;
  std::vector<Vec3> neighbours, scratch, fan_polygon;
  for (std::size_t k = 0; k < m; ++k) {
    SphericalCell& cell = cells[static_cast<std::size_t>(distinct[k].index)];
    const std::span<const Corner> around(corners.get() + start[k], start[k + 1] - start[k]);
    if (around.empty()) continue;
    const bool fan = fan_order(around, order);
    if (fan) polygon_through(points[k], points, around, centres, order, cell.polygon);
    if (fan && convex(cell.polygon)) continue;
    // The cell bounded by the bisectors of its Delaunay neighbours, clipped: where the fan is no
    // simple cycle, and where it is not convex if the clipped cell has the fan's area (around a
    // site a rounding from another, the fan is right and the clip is not).
    const double fan_area = fan ? cell.polygon.area_around(points[k]) : 0.0;
    fan_polygon.swap(cell.polygon.vertices);
    neighbours.clear();
    for (const Corner& c : around) neighbours.push_back(points[static_cast<std::size_t>(c.from)]);
    voronoi_cell(points[k], neighbours, nullptr, cell, scratch);
    if (fan && !(std::abs(cell.area() - fan_area) <= 1e-12 * (1.0 + fan_area)))
      cell.polygon.vertices.swap(fan_polygon), cell.whole_sphere = false;
  }
}

void sweep_delaunay(std::span<const Vec3> sites, std::vector<std::array<std::int32_t, 3>>& triangles) {
  triangles.clear();
  const Eigen::Matrix3d turn = sweep_frame();
  const std::vector<SweepSite> s = sorted_sites(sites, turn);
  if (s.size() < 3) return;
  triangles.reserve(2 * s.size());
  Sweep(s, turn, triangles, false).run();
}

}  // namespace voroswarm::geometry::sphere
