// The keys of the mission's time-varying parts (thesis 4.1.2, 4.1.6, 4.2): targets that move,
// jump and appear, the team's events, obstacles, and where the ground station stands.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "voroswarm/scenario/internal/key_builders.hpp"

namespace voroswarm::scenario::internal {
namespace {

// ---- targets (thesis 4.1.2) ----

using Path = density::TargetPath;

// [[t, value], ...] in increasing t >= 0, each value > 0 (positive) or >= 0.
density::Schedule read_schedule(const YamlReader& in, const YAML::Node& n, const std::string& key, bool positive) {
  density::Schedule schedule;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string at = key + "[" + std::to_string(k) + "]";
    const Vec2 knot = in.point(n[k], at);  // [t, value]
    if (!(knot.x() >= 0.0)) in.fail(n[k], at, "expected a time >= 0, got " + format_number(knot.x()));
    if (!schedule.knots.empty() && !(knot.x() > schedule.knots.back().first))
      in.fail(n[k], at, format_number(knot.x()) + " s is not after the time before it (" + format_number(schedule.knots.back().first) + " s)");
    if (positive ? !(knot.y() > 0.0) : !(knot.y() >= 0.0))
      in.fail(n[k], at, std::string("expected a value ") + (positive ? "> 0" : ">= 0") + ", got " + format_number(knot.y()));
    schedule.knots.emplace_back(knot.x(), knot.y());
  }
  if (schedule.knots.empty()) in.fail(n, key, "expected [[t, value], ...] with at least one knot");
  return schedule;
}

// The spread of a target: sigma (a number, or a schedule [[t, σ], ...]) or covariance.
Eigen::Matrix2d read_spread(const YamlReader& in, const YAML::Node& n, const std::string& key, density::Schedule& sigma_schedule) {
  const bool has_sigma = bool(n["sigma"]), has_cov = bool(n["covariance"]);
  if (has_sigma == has_cov) in.fail(n, key, "expected exactly one of 'sigma' and 'covariance'");
  if (has_sigma && n["sigma"].IsSequence()) {
    sigma_schedule = read_schedule(in, n["sigma"], key + ".sigma", true);
    return sigma_schedule.knots.front().second * sigma_schedule.knots.front().second * Eigen::Matrix2d::Identity();
  }
  if (has_sigma) {
    const double sigma = in.finite_positive(n["sigma"], key + ".sigma");
    return sigma * sigma * Eigen::Matrix2d::Identity();
  }
  const YAML::Node c = n["covariance"];
  if (!c.IsSequence() || c.size() != 2) in.fail(c, key + ".covariance", "expected [[a, b], [b, c]]");
  Eigen::Matrix2d cov;
  for (int r = 0; r < 2; ++r) cov.row(r) = in.point(c[r], key + ".covariance[" + std::to_string(r) + "]").transpose();
  try {
    (void)density::Gaussian::with_covariance(Vec2::Zero(), cov, 1.0);
  } catch (const std::invalid_argument& e) {
    in.fail(c, key + ".covariance", e.what());
  }
  return cov;
}

Path read_path(const YamlReader& in, const YAML::Node& n, const std::string& key) {
  const char* kinds[] = {"at", "waypoints", "line", "circle", "lissajous"};
  int given = 0;
  for (const char* k : kinds) given += n[k] ? 1 : 0;
  if (given != 1) in.fail(n, key, "expected exactly one of 'at', 'waypoints', 'line', 'circle' and 'lissajous'");
  Path p;
  auto speed = [&] {
    if (!n["speed"]) in.fail(n, key + ".speed", "missing: a moving target needs a speed > 0");
    return in.finite_positive(n["speed"], key + ".speed");
  };
  if (n["at"]) {
    p.points = {in.point(n["at"], key + ".at")};
  } else if (n["waypoints"]) {
    p.kind = Path::Kind::waypoints;
    p.points = in.points(n["waypoints"], key + ".waypoints");
    if (p.points.size() < 2) in.fail(n["waypoints"], key + ".waypoints", "expected at least two points");
    p.speed_m_s = speed();
    if (n["loop"] && (!n["loop"].IsScalar() || !YAML::convert<bool>::decode(n["loop"], p.loop)))
      in.fail(n["loop"], key + ".loop", "expected true or false, got " + YamlReader::shown(n["loop"]));
  } else if (n["line"]) {
    p.kind = Path::Kind::line;
    p.points = in.points(n["line"], key + ".line");
    if (p.points.size() != 2) in.fail(n["line"], key + ".line", "expected [[x, y], [x, y]], its two ends");
    p.speed_m_s = speed();
  } else if (n["circle"]) {
    p.kind = Path::Kind::circle;
    const YAML::Node c = n["circle"];
    in.only_keys(c, key + ".circle", {"center", "radius"});
    if (!c["center"] || !c["radius"]) in.fail(c, key + ".circle", "expected {center: [x, y], radius: r}");
    p.center_W = in.point(c["center"], key + ".circle.center");
    p.radius_m = in.finite_positive(c["radius"], key + ".circle.radius");
    p.speed_m_s = speed();
    if (n["clockwise"] && (!n["clockwise"].IsScalar() || !YAML::convert<bool>::decode(n["clockwise"], p.clockwise)))
      in.fail(n["clockwise"], key + ".clockwise", "expected true or false, got " + YamlReader::shown(n["clockwise"]));
  } else {
    p.kind = Path::Kind::lissajous;
    const YAML::Node l = n["lissajous"];
    in.only_keys(l, key + ".lissajous", {"center", "amplitude", "frequency"});
    if (!l["center"] || !l["amplitude"] || !l["frequency"])
      in.fail(l, key + ".lissajous", "expected {center: [x, y], amplitude: [a_x, a_y], frequency: [f_x, f_y]}");
    p.center_W = in.point(l["center"], key + ".lissajous.center");
    p.amplitude_m = in.point(l["amplitude"], key + ".lissajous.amplitude");
    p.frequency_hz = in.point(l["frequency"], key + ".lissajous.frequency");
  }
  if (n["phase"]) {
    if (p.kind != Path::Kind::circle && p.kind != Path::Kind::lissajous)
      in.fail(n["phase"], key + ".phase", "applies to circle and lissajous only");
    p.phase_rad = in.number(n["phase"], key + ".phase");
    if (!std::isfinite(p.phase_rad)) in.fail(n["phase"], key + ".phase", "expected a finite angle [rad]");
  }
  if (n["speed"] && p.kind != Path::Kind::waypoints && p.kind != Path::Kind::line && p.kind != Path::Kind::circle)
    in.fail(n["speed"], key + ".speed", "applies to waypoints, line and circle only");
  if (n["loop"] && p.kind != Path::Kind::waypoints) in.fail(n["loop"], key + ".loop", "applies to waypoints only");
  if (n["clockwise"] && p.kind != Path::Kind::circle) in.fail(n["clockwise"], key + ".clockwise", "applies to circle only");
  if (const YAML::Node jumps = n["jumps"]) {
    if (p.kind != Path::Kind::fixed) in.fail(jumps, key + ".jumps", "a target that jumps stands still between jumps: give it 'at'");
    if (!jumps.IsSequence()) in.fail(jumps, key + ".jumps", "expected a list of {t: s, to: [x, y]}");
    for (std::size_t j = 0; j < jumps.size(); ++j) {
      const std::string at = key + ".jumps[" + std::to_string(j) + "]";
      in.only_keys(jumps[j], at, {"t", "to"});
      if (!jumps[j]["t"] || !jumps[j]["to"]) in.fail(jumps[j], at, "expected {t: s, to: [x, y]}");
      const double t = in.non_negative(jumps[j]["t"], at + ".t");
      if (!p.jumps.empty() && !(t > p.jumps.back().t_s))
        in.fail(jumps[j]["t"], at + ".t", format_number(t) + " s is not after the jump before it (" + format_number(p.jumps.back().t_s) + " s)");
      p.jumps.push_back({t, in.point(jumps[j]["to"], at + ".to")});
    }
  }
  return p;
}

density::MovingTarget read_target(const YamlReader& in, const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) in.fail(n, key, "expected a mapping {at | waypoints | line | circle | lissajous, sigma, ...}");
  in.only_keys(n, key, {"at", "waypoints", "line", "circle", "lissajous", "speed", "loop", "clockwise", "phase", "jumps", "sigma",
                        "covariance", "weight", "appear", "disappear", "detectable"});
  density::MovingTarget t;
  t.path = read_path(in, n, key);
  t.covariance_m2 = read_spread(in, n, key, t.sigma_schedule);
  if (n["weight"] && n["weight"].IsSequence()) {
    t.weight_schedule = read_schedule(in, n["weight"], key + ".weight", false);
    t.weight = t.weight_schedule.knots.front().second;
  } else if (n["weight"]) {
    t.weight = in.non_negative(n["weight"], key + ".weight");
    if (!std::isfinite(t.weight)) in.fail(n["weight"], key + ".weight", "expected a finite number >= 0");
  }
  if (n["appear"]) t.appear_s = in.non_negative(n["appear"], key + ".appear");
  if (n["detectable"] && (!n["detectable"].IsScalar() || !YAML::convert<bool>::decode(n["detectable"], t.detectable)))
    in.fail(n["detectable"], key + ".detectable", "expected true or false, got " + YamlReader::shown(n["detectable"]));
  if (n["disappear"]) {
    t.disappear_s = in.positive(n["disappear"], key + ".disappear");
    if (!(t.disappear_s > t.appear_s))
      in.fail(n["disappear"], key + ".disappear", format_number(t.disappear_s) + " s is not after appear (" + format_number(t.appear_s) + " s): the target never exists");
  }
  return t;
}

// A path's keys, into a mapping already open.
void emit_path(YAML::Emitter& out, const Path& p) {
  auto points = [&](const char* name) {
    out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const Vec2& q : p.points) emit_point(out, q);
    out << YAML::EndSeq;
  };
  auto key_number = [&](const char* name, double v) {
    out << YAML::Key << name << YAML::Value;
    emit_number(out, v);
  };
  switch (p.kind) {
    case Path::Kind::fixed:
      out << YAML::Key << "at" << YAML::Value;
      emit_point(out, p.points.front());
      break;
    case Path::Kind::waypoints:
      points("waypoints");
      if (p.loop) out << YAML::Key << "loop" << YAML::Value << true;
      break;
    case Path::Kind::line:
      points("line");
      break;
    case Path::Kind::circle:
      out << YAML::Key << "circle" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
      emit_point(out, p.center_W);
      key_number("radius", p.radius_m);
      out << YAML::EndMap;
      if (p.clockwise) out << YAML::Key << "clockwise" << YAML::Value << true;
      break;
    case Path::Kind::lissajous:
      out << YAML::Key << "lissajous" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
      emit_point(out, p.center_W);
      out << YAML::Key << "amplitude" << YAML::Value;
      emit_point(out, p.amplitude_m);
      out << YAML::Key << "frequency" << YAML::Value;
      emit_point(out, p.frequency_hz);
      out << YAML::EndMap;
      break;
  }
  if (p.kind == Path::Kind::waypoints || p.kind == Path::Kind::line || p.kind == Path::Kind::circle) key_number("speed", p.speed_m_s);
  if ((p.kind == Path::Kind::circle || p.kind == Path::Kind::lissajous) && p.phase_rad != 0.0) key_number("phase", p.phase_rad);
  if (!p.jumps.empty()) {
    out << YAML::Key << "jumps" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const Path::Jump& j : p.jumps) {
      out << YAML::Flow << YAML::BeginMap;
      key_number("t", j.t_s);
      out << YAML::Key << "to" << YAML::Value;
      emit_point(out, j.to_W);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
}

void emit_target(YAML::Emitter& out, const density::MovingTarget& t) {
  out << YAML::Flow << YAML::BeginMap;
  emit_path(out, t.path);
  auto key_number = [&](const char* name, double v) {
    out << YAML::Key << name << YAML::Value;
    emit_number(out, v);
  };
  auto schedule = [&](const char* name, const density::Schedule& sch) {
    out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& [time, value] : sch.knots) emit_point(out, Vec2(time, value));
    out << YAML::EndSeq;
  };
  const Eigen::Matrix2d& c = t.covariance_m2;
  if (!t.sigma_schedule.knots.empty()) {
    schedule("sigma", t.sigma_schedule);
  } else if (c(0, 1) == 0.0 && c(1, 0) == 0.0 && c(0, 0) == c(1, 1)) {
    key_number("sigma", std::sqrt(c(0, 0)));
  } else {
    out << YAML::Key << "covariance" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    emit_point(out, c.row(0).transpose());
    emit_point(out, c.row(1).transpose());
    out << YAML::EndSeq;
  }
  if (t.weight_schedule.knots.empty()) {
    key_number("weight", t.weight);
  } else {
    schedule("weight", t.weight_schedule);
  }
  if (t.appear_s != 0.0) key_number("appear", t.appear_s);
  if (std::isfinite(t.disappear_s)) key_number("disappear", t.disappear_s);
  if (t.detectable) out << YAML::Key << "detectable" << YAML::Value << true;
  out << YAML::EndMap;
}

}  // namespace

Key targets_key() {
  Key k = described("density.targets",
                    "list of {at: [x, y] | waypoints: [[x, y], ...] | line: [[x, y], [x, y]] | circle: {center, radius} | "
                    "lissajous: {center, amplitude, frequency}, speed, loop, clockwise, phase, jumps: [{t, to}], sigma | covariance, weight, "
                    "appear, disappear, detectable}; sigma and weight may be schedules [[t, value], ...]",
                    "m, s", "[]",
                    "Gaussians that move (waypoints at speed, stopping at the last or looping; a line back and forth; a circle "
                    "counter-clockwise, or clockwise; a Lissajous figure x = a_x sin(2π f_x τ + phase), y = a_y sin(2π f_y τ)), jump (at "
                    "absolute times, from 'at'), appear and disappear (present on [appear, disappear)); τ is the time since "
                    "the target appeared; a schedule [[t, value], ...] varies sigma or weight linearly between its knots (held "
                    "before the first and after the last); with none present φ is density.uniform alone; a detectable target is an "
                    "object the cameras see (perception.enabled), known to the drones only through them");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    if (!n.IsSequence()) in.fail(n, "density.targets", "expected a list, got " + YamlReader::shown(n));
    s.coverage.targets.clear();
    for (std::size_t i = 0; i < n.size(); ++i)
      s.coverage.targets.push_back(read_target(in, n[i], "density.targets[" + std::to_string(i) + "]"));
  };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    out << YAML::BeginSeq;
    for (const density::MovingTarget& t : s.coverage.targets) emit_target(out, t);
    out << YAML::EndSeq;
  };
  k.omitted = [](const Scenario& s) { return s.coverage.targets.empty(); };
  return k;
}

// ---- team events (thesis 4.1.6) ----

namespace {

TeamEvent read_event(const YamlReader& in, const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) in.fail(n, key, "expected {t: s, fail: id, then: land | hover | drop} or {t: s, join: [x, y]}");
  in.only_keys(n, key, {"t", "fail", "then", "join"});
  if (!n["t"]) in.fail(n, key + ".t", "missing");
  TeamEvent e;
  e.t_s = in.non_negative(n["t"], key + ".t");
  if (bool(n["fail"]) == bool(n["join"])) in.fail(n, key, "expected exactly one of 'fail' and 'join'");
  if (n["join"]) {
    e.kind = TeamEvent::Kind::join;
    e.at_W = in.point(n["join"], key + ".join");
    if (n["then"]) in.fail(n["then"], key + ".then", "applies to fail only");
    return e;
  }
  e.id = static_cast<std::int32_t>(in.integer(n["fail"], key + ".fail", 0, std::numeric_limits<std::int32_t>::max()));
  if (n["then"]) {
    const std::string then = in.text(n["then"], key + ".then");
    if (then == "land") e.then = TeamEvent::Then::land;
    else if (then == "hover") e.then = TeamEvent::Then::hover;
    else if (then == "drop") e.then = TeamEvent::Then::drop;
    else in.fail(n["then"], key + ".then", "expected land, hover or drop, got '" + then + "'");
  }
  return e;
}

}  // namespace

Key events_key() {
  Key k = described("events", "list of {t, fail: id, then: land | hover | drop} or {t, join: [x, y]}", "s, m", "[]",
                    "changes to the team, in time order: a drone fails (stops beaconing and ticking; its vehicle then "
                    "lands and leaves, hovers, or leaves at once; default land), or a new drone joins at a place (ids "
                    "team.count, team.count + 1, ... in order); the others notice only through radio.timeout; events after the end do not happen");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    if (!n.IsSequence()) in.fail(n, "events", "expected a list, got " + YamlReader::shown(n));
    s.events.clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string key = "events[" + std::to_string(i) + "]";
      s.events.push_back(read_event(in, n[i], key));
      if (i > 0 && s.events[i].t_s < s.events[i - 1].t_s)
        in.fail(n[i]["t"], key + ".t", format_number(s.events[i].t_s) + " s is before the event listed before it (" +
                                           format_number(s.events[i - 1].t_s) + " s): list events in time order");
    }
  };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    out << YAML::BeginSeq;
    for (const TeamEvent& e : s.events) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "t" << YAML::Value;
      emit_number(out, e.t_s);
      if (e.kind == TeamEvent::Kind::join) {
        out << YAML::Key << "join" << YAML::Value;
        emit_point(out, e.at_W);
      } else {
        const char* then = e.then == TeamEvent::Then::land ? "land" : e.then == TeamEvent::Then::hover ? "hover" : "drop";
        out << YAML::Key << "fail" << YAML::Value << e.id << YAML::Key << "then" << YAML::Value << then;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  };
  k.omitted = [](const Scenario& s) { return s.events.empty(); };
  return k;
}

Key cluster_paths_key() {
  Key k = described("clusters.paths", "list of {at | waypoints | line | circle | lissajous, speed, loop, clockwise, phase, jumps}",
                    "m, s", "[]",
                    "the virtual agent of cluster k follows paths[k] (τ = t, the syntax of density.targets' paths) instead of "
                    "moving by Lloyd; clusters past the list move by Lloyd");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    if (!n.IsSequence()) in.fail(n, "clusters.paths", "expected a list, got " + YamlReader::shown(n));
    s.clusters.paths.clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string key = "clusters.paths[" + std::to_string(i) + "]";
      if (!n[i].IsMap()) in.fail(n[i], key, "expected a mapping {at | waypoints | line | circle | lissajous, ...}");
      in.only_keys(n[i], key, {"at", "waypoints", "line", "circle", "lissajous", "speed", "loop", "clockwise", "phase", "jumps"});
      s.clusters.paths.push_back(read_path(in, n[i], key));
    }
  };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    out << YAML::BeginSeq;
    for (const Path& p : s.clusters.paths) {
      out << YAML::Flow << YAML::BeginMap;
      emit_path(out, p);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  };
  k.omitted = [](const Scenario& s) { return s.clusters.paths.empty(); };
  return k;
}

Key obstacles_key() {
  Key k = described("obstacles", "list of {center: [x, y], radius: r}", "m", "[]",
                    "discs in the world; a drone sees those whose edge lies within sensing.range of it, and its safety filter "
                    "keeps clear of them (with safety.enabled)");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    if (!n.IsSequence()) in.fail(n, "obstacles", "expected a list, got " + YamlReader::shown(n));
    s.obstacles.clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string key = "obstacles[" + std::to_string(i) + "]";
      if (!n[i].IsMap()) in.fail(n[i], key, "expected {center: [x, y], radius: r}");
      in.only_keys(n[i], key, {"center", "radius"});
      if (!n[i]["center"] || !n[i]["radius"]) in.fail(n[i], key, "expected {center: [x, y], radius: r}");
      s.obstacles.push_back({in.point(n[i]["center"], key + ".center"), in.finite_positive(n[i]["radius"], key + ".radius")});
    }
  };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    out << YAML::BeginSeq;
    for (const agent::Obstacle& o : s.obstacles) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
      emit_point(out, o.center_W);
      out << YAML::Key << "radius" << YAML::Value;
      emit_number(out, o.radius_m);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  };
  k.check = [](const Scenario& s) -> std::optional<std::string> {
    for (std::size_t i = 0; i < s.obstacles.size(); ++i)
      if (!s.obstacles[i].center_W.allFinite() || !(s.obstacles[i].radius_m > 0.0 && std::isfinite(s.obstacles[i].radius_m)))
        return std::string("[").append(std::to_string(i)).append("]: expected a finite centre and a finite radius > 0");
    return std::nullopt;
  };
  k.omitted = [](const Scenario& s) { return s.obstacles.empty(); };
  return k;
}

Key uplink_position_key() {
  Key k = described("uplink.position", "[x, y]", "m", "centroid of Q", "where the ground station stands");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) { s.uplink.position_W = in.point(n, "uplink.position"); };
  k.write = [](YAML::Emitter& out, const Scenario& s) { emit_point(out, *s.uplink.position_W); };
  k.omitted = [](const Scenario& s) { return !s.uplink.position_W.has_value(); };
  return k;
}

}  // namespace voroswarm::scenario::internal
