#include "voroswarm/sim/journaled_crew.hpp"

#include <cstring>
#include <sstream>
#include <stdexcept>

namespace voroswarm::sim {
namespace {

// The file: a header ("VSWJ", version, the scenario's FNV-1a hash, the team size), then records
// of fixed size for their kind: kind, step, and per slot whether it answered and the answer's
// fields (zeros for none). Native byte order: a journal is resumed on the machine that wrote it.
constexpr char kMagic[4] = {'V', 'S', 'W', 'J'};
constexpr std::uint32_t kVersion = 1;
constexpr std::size_t kHeaderBytes = 4 + 4 + 8 + 8;
constexpr std::size_t kBeaconBytes = 1 + 4 + 15 * 8;
constexpr std::size_t kSetPointBytes = 1 + 1 + 4 * 8 + 1 + 8;

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

struct Cursor {
  const std::string& in;
  std::size_t at = 0;
  template <class T>
  T get() {
    T value;
    std::memcpy(&value, in.data() + at, sizeof(T));
    at += sizeof(T);
    return value;
  }
};

void put_vec(std::string& out, const auto& v) {
  for (Eigen::Index k = 0; k < v.size(); ++k) put(out, v[k]);
}
template <class V>
V get_vec(Cursor& c) {
  V v;
  for (Eigen::Index k = 0; k < v.size(); ++k) v[k] = c.get<double>();
  return v;
}

void put_beacon(std::string& out, const std::optional<agent::Beacon>& b) {
  const agent::Beacon none;
  const agent::Beacon& v = b ? *b : none;
  put<std::uint8_t>(out, b ? 1 : 0);
  put<std::int32_t>(out, v.sender_id);
  put(out, v.sent_s);
  put_vec(out, v.p_W), put_vec(out, v.v_W);
  put(out, v.altitude_m), put(out, v.psi_stamp_s);
  put_vec(out, v.psi_W), put_vec(out, v.seen_from_W);
  put(out, v.seen_azimuth_rad), put(out, v.seen_elevation_rad), put(out, v.seen_s);
}

std::optional<agent::Beacon> get_beacon(Cursor& c) {
  const bool answered = c.get<std::uint8_t>() != 0;
  agent::Beacon v;
  v.sender_id = c.get<std::int32_t>();
  v.sent_s = c.get<double>();
  v.p_W = get_vec<Vec2>(c), v.v_W = get_vec<Vec2>(c);
  v.altitude_m = c.get<double>(), v.psi_stamp_s = c.get<double>();
  v.psi_W = get_vec<Vec2>(c), v.seen_from_W = get_vec<Vec3>(c);
  v.seen_azimuth_rad = c.get<double>(), v.seen_elevation_rad = c.get<double>(), v.seen_s = c.get<double>();
  return answered ? std::optional(v) : std::nullopt;
}

void put_set_point(std::string& out, const std::optional<agent::SetPoint>& s) {
  const agent::SetPoint none;
  const agent::SetPoint& v = s ? *s : none;
  put<std::uint8_t>(out, s ? 1 : 0);
  put<std::uint8_t>(out, static_cast<std::uint8_t>(v.phase));
  put_vec(out, v.velocity_W);
  put(out, v.altitude_m);
  put<std::uint8_t>(out, v.yaw_W_rad ? 1 : 0);
  put(out, v.yaw_W_rad.value_or(0.0));
}

std::optional<agent::SetPoint> get_set_point(Cursor& c) {
  const bool answered = c.get<std::uint8_t>() != 0;
  agent::SetPoint v;
  v.phase = static_cast<agent::MissionPhase>(c.get<std::uint8_t>());
  v.velocity_W = get_vec<Vec3>(c);
  v.altitude_m = c.get<double>();
  const bool has_yaw = c.get<std::uint8_t>() != 0;
  const double yaw = c.get<double>();
  if (has_yaw) v.yaw_W_rad = yaw;
  return answered ? std::optional(v) : std::nullopt;
}

std::string header(const std::string& scenario_yaml, std::size_t drones) {
  std::string out(kMagic, 4);
  put(out, kVersion);
  put<std::uint64_t>(out, fnv1a(scenario_yaml));
  put<std::uint64_t>(out, drones);
  return out;
}

}  // namespace

Journal::Journal(const std::filesystem::path& path, const std::string& scenario_yaml, std::size_t drones, bool resume)
    : path_(path), drones_(drones) {
  const std::string expected = header(scenario_yaml, drones);
  if (resume) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path.string() + ": no journal to resume from (a world writes it as it runs)");
    std::ostringstream text;
    text << in.rdbuf();
    const std::string bytes = text.str();
    if (bytes.size() < kHeaderBytes || bytes.compare(0, 4, kMagic, 4) != 0)
      throw std::runtime_error(path.string() + ": not a world's journal");
    if (bytes.compare(0, kHeaderBytes, expected) != 0)
      throw std::runtime_error(path.string() + ": the journal of another scenario, team size or version; resume with the scenario and --set "
                               "options of the run that wrote it, or start afresh with --overwrite");
    Cursor c{bytes, kHeaderBytes};
    while (c.at + 9 <= bytes.size()) {
      const auto kind = static_cast<JournalRecord::Kind>(bytes[c.at]);
      const std::size_t each = kind == JournalRecord::Kind::beacons ? kBeaconBytes : kind == JournalRecord::Kind::set_points ? kSetPointBytes : 0;
      if (each == 0) throw std::runtime_error(path.string() + ": byte " + std::to_string(c.at) + ": not a journal record");
      if (c.at + 9 + drones * each > bytes.size()) break;  // cut short by the writer's death
      JournalRecord r;
      r.kind = static_cast<JournalRecord::Kind>(c.get<std::uint8_t>());
      r.step = c.get<std::int64_t>();
      for (std::size_t k = 0; k < drones; ++k)
        if (kind == JournalRecord::Kind::beacons) r.beacons.push_back(get_beacon(c));
        else r.set_points.push_back(get_set_point(c));
      read_back_.push_back(std::move(r));
    }
    in.close();
    std::filesystem::resize_file(path, c.at);
    out_.open(path, std::ios::binary | std::ios::app);
  } else {
    out_.open(path, std::ios::binary | std::ios::trunc);
    out_.write(expected.data(), static_cast<std::streamsize>(expected.size()));
  }
  if (!out_.flush()) throw std::runtime_error(path.string() + ": cannot write the journal");
}

void Journal::append(const JournalRecord& record) {
  buffer_.clear();
  put<std::uint8_t>(buffer_, static_cast<std::uint8_t>(record.kind));
  put<std::int64_t>(buffer_, record.step);
  for (std::size_t k = 0; k < drones_; ++k)
    if (record.kind == JournalRecord::Kind::beacons) put_beacon(buffer_, record.beacons[k]);
    else put_set_point(buffer_, record.set_points[k]);
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  if (!out_.flush()) throw std::runtime_error(path_.string() + ": cannot write the journal");
}

JournaledCrew::JournaledCrew(RemoteCrew& live, Journal& journal) : live_(live), journal_(journal) {}

JournalRecord& JournaledCrew::replayed(JournalRecord::Kind kind, std::int64_t step) {
  JournalRecord& r = journal_.read_back()[next_];
  if (r.kind != kind || r.step != step)
    throw std::runtime_error(journal_.path().string() + ": record " + std::to_string(next_) + " holds the " +
                             (r.kind == JournalRecord::Kind::beacons ? "beacons" : "set-points") + " of step " + std::to_string(r.step) +
                             ", the replay asks for the " + (kind == JournalRecord::Kind::beacons ? "beacons" : "set-points") +
                             " of step " + std::to_string(step) + " (written by another build?)");
  ++next_;
  return r;
}

void JournaledCrew::measure(std::size_t slot, const agent::Measurement& measurement) {
  if (!replaying()) live_.measure(slot, measurement);
}

void JournaledCrew::see_obstacles(std::size_t slot, std::span<const agent::Obstacle> obstacles) {
  if (!replaying()) live_.see_obstacles(slot, obstacles);
}

void JournaledCrew::update_belief(std::size_t slot, const agent::DensityBelief& belief) {
  if (!replaying()) live_.update_belief(slot, belief);
}

void JournaledCrew::see(std::size_t slot, std::span<const perception::Detection> detections) {
  if (!replaying()) live_.see(slot, detections);
}

void JournaledCrew::sensed(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission) {
  if (!replaying()) live_.sensed(step, now_s, in_mission);
}

void JournaledCrew::receive(std::size_t slot, const agent::Beacon& beacon) {
  if (!replaying()) live_.receive(slot, beacon);
}

void JournaledCrew::beacons(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
                            std::vector<std::optional<agent::Beacon>>& out) {
  if (replaying()) return void(out = std::move(replayed(JournalRecord::Kind::beacons, step).beacons));
  live_.beacons(step, now_s, in_mission, out);
  record_.kind = JournalRecord::Kind::beacons, record_.step = step, record_.beacons = out;
  journal_.append(record_);
}

void JournaledCrew::tick(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
                         std::vector<std::optional<agent::SetPoint>>& out) {
  if (replaying()) return void(out = std::move(replayed(JournalRecord::Kind::set_points, step).set_points));
  live_.tick(step, now_s, in_mission, out);
  record_.kind = JournalRecord::Kind::set_points, record_.step = step, record_.set_points = out;
  journal_.append(record_);
}

}  // namespace voroswarm::sim
