// The checks across keys (docs/scenario.md, "Checks across keys"): each names the key it blames,
// and the key whose line stands in for it when that one was left out.
#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/scenario/internal/key_table.hpp"

namespace voroswarm::scenario::internal {
namespace {

template <class T>
using Member = T& (*)(Scenario&);

// "[i]", appended piece by piece (GCC 12 misreads "[" + std::to_string(i) as an overlapping copy).
std::string bracketed(std::size_t i) {
  std::string text = "[";
  text += std::to_string(i);
  text += ']';
  return text;
}

// "(x, y)", likewise.
std::string parenthesised(const Vec2& p) {
  std::string text = "(";
  text += format_number(p.x());
  text += ", ";
  text += format_number(p.y());
  text += ')';
  return text;
}

// Every position inside Q and no two the same; coincident pairs are neighbours in
// lexicographic order, so this is O(n log n) for large teams.
std::optional<std::string> positions_problem(const geometry::ConvexPolygon& q, const std::vector<Vec2>& p) {
  auto at = [&](std::size_t i) {
    return bracketed(i) + " = " + parenthesised(p[i]);
  };
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!q.contains(p[i])) return at(i) + " lies outside the domain";
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x() != p[b].x() ? p[a].x() < p[b].x() : p[a].y() != p[b].y() ? p[a].y() < p[b].y() : a < b;
  });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (p[order[k]] == p[order[k - 1]]) return at(order[k]) + " coincides with [" + std::to_string(order[k - 1]) + "]";
  return std::nullopt;
}

// ---- checks across keys ----

// `only_if`, when given, limits the rule to the scenarios where the rate is used.
Rule divides_time_step(std::string key, Member<double> rate, bool (*only_if)(const Scenario&) = nullptr,
                       const char* when = "(quadrotor) ") {
  return Rule{key, "time_step",
              std::string(only_if ? when : "") + "one period of " + key + " is a whole number of time steps",
              [rate, only_if](const Scenario& s) -> std::optional<std::string> {
                if (only_if && !only_if(s)) return std::nullopt;
                return period_problem(rate(const_cast<Scenario&>(s)), s.time_step_s);
              }};
}

std::vector<Rule> make_rules() {
  std::vector<Rule> rules = {
      divides_time_step(
          "controller.rate", [](Scenario & s) -> auto& { return s.controller.rate_hz; }),
      divides_time_step(
          "radio.rate", [](Scenario & s) -> auto& { return s.radio.rate_hz; }),
      divides_time_step(
          "log_rate", [](Scenario & s) -> auto& { return s.log_rate_hz; }),
      divides_time_step(
          "metrics_rate", [](Scenario & s) -> auto& { return s.metrics_rate_hz; }),
      Rule{"duration", "", "the duration is at least one time step",
           [](const Scenario& s) -> std::optional<std::string> {
             if (s.duration_s >= s.time_step_s) return std::nullopt;
             return "is shorter than one time_step";
           }},
      Rule{"duration", "time_step", "the duration is a whole number of time steps",
           [](const Scenario& s) -> std::optional<std::string> {
             const double steps = s.duration_s / s.time_step_s;
             if (std::abs(steps - std::round(steps)) <= 1e-9 * std::max(1.0, steps)) return std::nullopt;
             return format_number(s.duration_s) + " s is not a whole number of time steps of " + format_number(s.time_step_s) +
                    " s (" + format_number(steps) + ")";
           }},
      Rule{"clusters.link_range", "clusters.size", "cluster mates may be farther apart than the safety distance",
           [](const Scenario& s) -> std::optional<std::string> {
             if (!s.clusters.enabled() || !s.safety.enabled || s.clusters.link_range_m > s.safety.min_separation_m) return std::nullopt;
             return format_number(s.clusters.link_range_m) + " m is not above safety.min_separation (" +
                    format_number(s.safety.min_separation_m) + " m): no distance keeps a cluster both linked and safe";
           }},
      Rule{"team.positions", "team.count", "explicit start positions lie in the domain and are distinct",
           [](const Scenario& s) -> std::optional<std::string> { return positions_problem(s.coverage.domain, s.team.positions_W); }},
      Rule{"team.spawn.center", "", "the spawn centre lies in the domain",
           [](const Scenario& s) -> std::optional<std::string> {
             if (!s.team.positions_W.empty() || !s.team.spawn_center_W || s.coverage.domain.contains(*s.team.spawn_center_W))
               return std::nullopt;
             return parenthesised(*s.team.spawn_center_W) + " lies outside the domain";
           }},
      Rule{"team.spawn.radius", "team.count", "a spawned team of two or more has room: a spawn radius > 0",
           [](const Scenario& s) -> std::optional<std::string> {
             if (!s.team.positions_W.empty() || s.team.count < 2 || s.team.spawn_radius_m > 0.0) return std::nullopt;
             return "0 puts every drone on one point; give a radius > 0";
           }},
      Rule{"wind", "", "wind is given only for a vehicle model that feels it (quadrotor)",
           [](const Scenario& s) -> std::optional<std::string> {
             const bool windy = !s.wind.velocity_W.isZero() || s.wind.gust_std_m_s > 0.0;
             if (!windy || s.vehicle.model == VehicleModel::quadrotor) return std::nullopt;
             return "has no effect on single integrators (vehicle.model: single_integrator); set vehicle.model: quadrotor or leave wind out";
           }},
      Rule{"duration", "vehicle.climb_rate", "with take-off, the duration leaves time for coverage between climb and descent",
           [](const Scenario& s) -> std::optional<std::string> {
             const agent::MissionPlan m = agent_config(s).mission;
             if (m.landing_start_s > m.coverage_start_s) return std::nullopt;
             return format_number(s.duration_s) + " s leaves no time for coverage between take-off and landing (" +
                    format_number(m.coverage_start_s) + " s each at vehicle.climb_rate)";
           }},
      Rule{"hemisphere.start", "", "the hemisphere phase starts in coverage, after take-off and before landing or the end",
           [](const Scenario& s) -> std::optional<std::string> {
             const agent::MissionPlan m = agent_config(s).mission;
             const double until_s = std::min(m.landing_start_s, s.duration_s);
             if (!s.hemisphere.enabled() || (s.hemisphere.start_s >= m.coverage_start_s && s.hemisphere.start_s < until_s))
               return std::nullopt;
             return format_number(s.hemisphere.start_s) + " s is outside coverage, from " + format_number(m.coverage_start_s) +
                    " s to " + format_number(until_s) + " s";
           }},
      Rule{"hemisphere.end", "hemisphere.start", "the hemisphere phase ends after it starts",
           [](const Scenario& s) -> std::optional<std::string> {
             if (!s.hemisphere.enabled() || s.hemisphere.end_s > s.hemisphere.start_s) return std::nullopt;
             return format_number(s.hemisphere.end_s) + " s is not after hemisphere.start = " + format_number(s.hemisphere.start_s) + " s";
           }},
      Rule{"hemisphere.sensing_range", "hemisphere.min_elevation", "a sensing range on the hemisphere goes without a minimum elevation",
           [](const Scenario& s) -> std::optional<std::string> {
             const HemisphereSetup& h = s.hemisphere;
             if (!h.enabled() || !std::isfinite(h.sensing_range_m) || !(h.min_elevation_rad > 0.0)) return std::nullopt;
             return "a cell limited both by a sensing range and by hemisphere.min_elevation = " + format_number(h.min_elevation_rad) +
                    " rad is not built; leave one of them out";
           }},
      Rule{"hemisphere.sensing_range", "hemisphere.radius", "the sensing range is less than a quarter great circle at every radius",
           [](const Scenario& s) -> std::optional<std::string> {
             const HemisphereSetup& h = s.hemisphere;
             double smallest_m = h.radius_m;
             for (const agent::RadiusChange& c : h.radius_changes) smallest_m = std::min(smallest_m, c.radius_m);
             if (!h.enabled() || !std::isfinite(h.sensing_range_m) || h.sensing_range_m < 0.5 * std::numbers::pi * smallest_m)
               return std::nullopt;
             return format_number(h.sensing_range_m) + " m reaches a quarter great circle (" + format_number(0.5 * std::numbers::pi * smallest_m) +
                    " m at the smallest radius, " + format_number(smallest_m) + " m); .inf: unlimited";
           }},
      Rule{"team.count", "", "team.count equals the number of team.positions when both are given",
           [](const Scenario& s) -> std::optional<std::string> {
             if (s.team.positions_W.empty() || static_cast<std::size_t>(s.team.count) == s.team.positions_W.size())
               return std::nullopt;
             return std::to_string(s.team.count) + " disagrees with the " + std::to_string(s.team.positions_W.size()) +
                    " team.positions given";
           }},
      Rule{"density", "", "the density is not zero everywhere",
           [](const Scenario& s) -> std::optional<std::string> {
             const density::Density& d = s.coverage.density;
             if (d.uniform_weight > 0.0) return std::nullopt;
             for (const density::Gaussian& g : d.gaussians)
               if (g.weight() > 0.0) return std::nullopt;
             for (const density::MovingTarget& t : s.coverage.targets) {
               if (t.weight > 0.0) return std::nullopt;
               for (const auto& knot : t.weight_schedule.knots)
                 if (knot.second > 0.0) return std::nullopt;
             }
             return d.gaussians.empty() ? std::string("is zero everywhere") : std::string("is zero everywhere: uniform 0 and every Gaussian of weight 0");
           }},
      Rule{"density.targets", "", "every target exists for some time: it disappears after it appears",
           [](const Scenario& s) -> std::optional<std::string> {
             for (std::size_t i = 0; i < s.coverage.targets.size(); ++i) {
               const density::MovingTarget& t = s.coverage.targets[i];
               if (!(t.disappear_s > t.appear_s))
                 return bracketed(i) + " disappears at " + format_number(t.disappear_s) + " s, not after it appears (" +
                        format_number(t.appear_s) + " s): it never exists";
             }
             return std::nullopt;
           }},
      Rule{"perception.enabled", "", "(with perception) some target is detectable: there is something for the cameras to see",
           [](const Scenario& s) -> std::optional<std::string> {
             if (!s.perception.enabled) return std::nullopt;
             for (const density::MovingTarget& t : s.coverage.targets)
               if (t.detectable) return std::nullopt;
             return std::string("no target of density.targets is detectable: mark the one the cameras see `detectable: true`");
           }},
      Rule{"perception.density.sigma_max", "", "(with perception) σ_max is at least σ_min",
           [](const Scenario& s) -> std::optional<std::string> {
             const perception::EstimateDensityConfig& d = s.perception.density;
             if (!s.perception.enabled || d.sigma_max_m >= d.sigma_min_m) return std::nullopt;
             return format_number(d.sigma_max_m) + " m is below perception.density.sigma_min = " + format_number(d.sigma_min_m) + " m";
           }},
      Rule{"events", "", "events are in time order, fail drones of the team once, and join inside the domain",
           [](const Scenario& s) -> std::optional<std::string> {
             std::int32_t ids = s.team.count;  // joined drones take the next ids
             std::vector<bool> failed(static_cast<std::size_t>(s.team.count), false);
             for (std::size_t i = 0; i < s.events.size(); ++i) {
               const TeamEvent& e = s.events[i];
               const std::string at = bracketed(i);
               if (i > 0 && e.t_s < s.events[i - 1].t_s) return at + ".t: before the event listed before it";
               if (e.kind == TeamEvent::Kind::join) {
                 if (!s.coverage.domain.contains(e.at_W))
                   return at + ".join: (" + format_number(e.at_W.x()) + ", " + format_number(e.at_W.y()) + ") lies outside the domain";
                 ++ids;
                 failed.push_back(false);
                 continue;
               }
               if (e.id < 0 || e.id >= ids)
                 return at + ".fail: no drone " + std::to_string(e.id) + " in the team at " + format_number(e.t_s) + " s (ids 0 to " +
                        std::to_string(ids - 1) + ")";
               if (failed[static_cast<std::size_t>(e.id)]) return at + ".fail: drone " + std::to_string(e.id) + " has failed already";
               failed[static_cast<std::size_t>(e.id)] = true;
             }
             return std::nullopt;
           }},
      divides_time_step(
          "uplink.rate", [](Scenario& s) -> auto& { return s.uplink.rate_hz; },
          [](const Scenario& s) { return !s.coverage.targets.empty(); }, "(with targets) "),
      divides_time_step(
          "vehicle.controller_rate", [](Scenario& s) -> auto& { return s.vehicle.controller_rate_hz; },
          [](const Scenario& s) { return s.vehicle.model == VehicleModel::quadrotor; }),
      Rule{"vehicle", "", "(quadrotor) the body, rotors and gains make a flyable vehicle",
           [](const Scenario& s) -> std::optional<std::string> {
             if (s.vehicle.model != VehicleModel::quadrotor) return std::nullopt;
             try {
               quadrotor_config(s).validate();
             } catch (const std::exception& e) {
               return std::string(e.what());
             }
             return std::nullopt;
           }},
  };
  return rules;
}

}  // namespace

std::optional<std::int64_t> whole_steps(double rate_hz, double step_s) {
  const double steps = 1.0 / (rate_hz * step_s), whole = std::round(steps);
  if (!(whole >= 1.0) || std::abs(steps - whole) > 1e-9 * whole) return std::nullopt;
  return static_cast<std::int64_t>(whole);
}

std::optional<std::string> period_problem(double rate_hz, double step_s) {
  if (whole_steps(rate_hz, step_s)) return std::nullopt;
  return "a period of 1/" + format_number(rate_hz) + " s is not a whole number of time steps of " + format_number(step_s) + " s";
}

std::span<const Rule> scenario_rules() {
  static const std::vector<Rule> rules = make_rules();
  return rules;
}

}  // namespace voroswarm::scenario::internal
