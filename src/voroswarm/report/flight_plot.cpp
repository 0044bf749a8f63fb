// The flight figure of a quadrotor run: altitude, tilt and rotor thrust against time, with the
// mission's phases and the vehicle's limits marked.
#include <algorithm>
#include <cmath>
#include <limits>

#include "voroswarm/report/plots.hpp"
#include "voroswarm/report/svg.hpp"

namespace voroswarm::report {
namespace {

using Field = float sim::FlightState::*;
constexpr std::size_t kVehicleLines = 8;  // more vehicles than this: the team's mean and range

// The team's extent at each sample, as a grey band of its own.
Series team_band(const sim::RunResult& r, const std::vector<std::size_t>& samples, Field lo_field, Field hi_field) {
  Series band;
  band.label = "team, least to most";
  band.color = "#777777";
  for (std::size_t k : samples) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const sim::FlightState& f : r.flight[k])
      if (std::isfinite(f.*lo_field)) lo = std::min(lo, static_cast<double>(f.*lo_field)), hi = std::max(hi, static_cast<double>(f.*hi_field));
    const bool any = lo <= hi;
    band.x.push_back(r.flight_t_s[k]);
    band.band_lo.push_back(any ? lo : std::numeric_limits<double>::quiet_NaN());
    band.band_hi.push_back(any ? hi : std::numeric_limits<double>::quiet_NaN());
  }
  return band;
}

// One line per vehicle, or for a larger team its mean with a band from its least to its most.
std::vector<Series> flight_series(const sim::RunResult& r, Field value, Field band_lo, Field band_hi) {
  const std::size_t n = r.flight.empty() ? 0 : r.flight.front().size();
  const std::vector<std::size_t> samples = thinned_indices(r.flight_t_s.size(), 600);
  auto of = [&](Field field) { return [&r, field](std::size_t k, std::size_t i) { return static_cast<double>(r.flight[k][i].*field); }; };
  std::vector<Series> out = team_series(r.flight_t_s, samples, n, kVehicleLines, of(value), of(band_lo), of(band_hi));
  if (n <= kVehicleLines && band_lo != value) out.push_back(team_band(r, samples, band_lo, band_hi));
  return out;
}

Chart flight_chart(const scenario::Scenario& s, const std::string& title, const std::string& y_label, std::vector<Series> series) {
  Chart c;
  c.title = title, c.x_label = "t [s]", c.y_label = y_label, c.series = std::move(series), c.legend = false;
  if (s.vehicle.takeoff) {
    const agent::MissionPlan mission = scenario::agent_config(s).mission;
    c.x_rules = {{mission.coverage_start_s, "coverage"}, {mission.landing_start_s, "landing"}};
  }
  return c;
}

}  // namespace

std::string flight_svg(const scenario::Scenario& s, const sim::RunResult& r, const std::string& title) {
  using F = sim::FlightState;
  const double w = 900, h = 250;
  std::vector<Series> legend = flight_series(r, &F::mean_thrust_N, &F::min_thrust_N, &F::max_thrust_N);
  for (Series& l : legend) l.x.clear(), l.y.clear();  // the legend keeps only what marks a band
  const double top = 30 + legend_height(legend, w - 40) + 4;
  SvgDocument doc(w, top + 3 * h);
  doc.text(w / 2, 20, title, 15, "middle");
  doc.legend(legend, 20, 26, w - 40);

  Chart altitude = flight_chart(s, "Altitude", "z [m]", flight_series(r, &F::altitude_m, &F::altitude_m, &F::altitude_m));
  altitude.y_rules = {{s.vehicle.altitude_m, "mission altitude"}};
  doc.chart(altitude, 0, top, w, h);

  doc.chart(flight_chart(s, "Tilt: angle of the thrust axis from the vertical", "tilt [°]",
                         flight_series(r, &F::tilt_deg, &F::tilt_deg, &F::tilt_deg)),
            0, top + h, w, h);

  const vehicle::QuadrotorConfig q = scenario::quadrotor_config(s);
  Chart thrust = flight_chart(s, "Rotor thrust: mean of the four rotors; band: the least and the most loaded rotor of the team",
                              "thrust [N]", flight_series(r, &F::mean_thrust_N, &F::min_thrust_N, &F::max_thrust_N));
  thrust.y_rules = {{q.body.mass_kg * q.body.gravity_m_s2 / 4.0, "hover"}, {q.rotors.max_thrust_N, "rotor limit"}};
  if (q.rotors.min_thrust_N > 0.0) thrust.y_rules.push_back({q.rotors.min_thrust_N, "idle"});
  doc.chart(thrust, 0, top + 2 * h, w, h);
  return doc.str();
}

}  // namespace voroswarm::report
