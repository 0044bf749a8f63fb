// `voroswarm hemisphere`: Lloyd on the hemisphere against the planar-projection baseline
// (thesis 5.3.3): H and E_CVT per iteration over seeds and team sizes, a table and a figure.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "apps/commands.hpp"
#include "voroswarm/batch/hemisphere_study.hpp"
#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/report/replay.hpp"
#include "voroswarm/report/run_output.hpp"

namespace voroswarm::apps {
namespace {

struct HemisphereOptions {
  std::string out;
  batch::HemisphereStudy study;
  double sigma_deg = 0.0;          // 0: uniform
  double bias_elevation_deg = 90.0;
  double reference_lat_deg = 30.0;
  bool html = false;
};

void print_table(const std::vector<batch::HemisphereSample>& samples) {
  std::cout << "method      drones  E_CVT [m] mean ± std     H [φ·m⁴] mean ± std\n";
  for (const auto& [key, per_iteration] : batch::hemisphere_summary(samples)) {
    const batch::HemisphereStats& last = per_iteration.back();
    std::printf("%-11s %6d  %9.4g ± %-9.3g  %12.6g ± %.3g\n", key.first.c_str(), key.second, last.cvt_error_m.mean,
                last.cvt_error_m.spread, last.H.mean, last.H.spread);
  }
}

void run_hemisphere(HemisphereOptions& o) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  o.study.reference_lat_rad = o.reference_lat_deg * kDeg;
  if (o.html) report::require_replay_viewer();
  if (o.sigma_deg > 0.0) {
    const double el = o.bias_elevation_deg * kDeg;
    o.study.density = density::sphere::SphericalDensity{0.0, {{Vec3(std::cos(el), 0.0, std::sin(el)), o.sigma_deg * kDeg, 1.0}}};
  }
  try {
    o.study.validate();
  } catch (const std::invalid_argument& e) {
    throw scenario::ScenarioError(std::string("hemisphere: ") + e.what());
  }
  const std::vector<batch::HemisphereSample> samples = batch::run_hemisphere_study(o.study);
  std::filesystem::create_directories(o.out);
  std::ostringstream csv;
  batch::write_hemisphere_csv(csv, samples);
  report::write_text_file(std::filesystem::path(o.out) / "hemisphere.csv", csv.str());
  const std::string density = o.sigma_deg > 0.0 ? "Gaussian σ = " + format_number(o.sigma_deg) + "°" : "uniform";
  report::write_text_file(std::filesystem::path(o.out) / "hemisphere.svg",
                          batch::hemisphere_svg(samples, "Hemisphere R = " + format_number(o.study.radius_m) + " m, " + density +
                                                             ", " + std::to_string(o.study.seeds) + " seeds"));
  if (o.html)
    report::write_text_file(std::filesystem::path(o.out) / "hemisphere.html",
                            report::replay_html(batch::hemisphere_replays(o.study), "voroswarm hemisphere: R = " +
                                                                                   format_number(o.study.radius_m) + " m, " + density));
  print_table(samples);
}

}  // namespace

void register_hemisphere(CLI::App& app) {
  auto o = std::make_shared<HemisphereOptions>();
  CLI::App* c = app.add_subcommand("hemisphere", "Lloyd on the hemisphere against the planar-projection baseline (thesis 5.3.3)");
  c->add_option("--out", o->out, "Folder for hemisphere.csv and hemisphere.svg")->required();
  c->add_option("--drones", o->study.drones, "Team sizes")->capture_default_str()->delimiter(',');
  c->add_option("--seeds", o->study.seeds, "Seeded random starts per team size")->capture_default_str()->check(CLI::Range(1, 100000));
  c->add_option("--iterations", o->study.iterations, "Lloyd iterations")->capture_default_str()->check(CLI::Range(0, 100000));
  c->add_option("--radius", o->study.radius_m, "Hemisphere radius R [m]")->capture_default_str();
  c->add_option("--sigma", o->sigma_deg, "Geodesic Gaussian's σ [deg]; 0: uniform density")->capture_default_str();
  c->add_option("--bias-elevation", o->bias_elevation_deg, "Elevation of the Gaussian's preferred direction [deg]")->capture_default_str();
  c->add_option("--subdivisions", o->study.subdivisions, "Gaussian integration: 4^s triangles per fan triangle")->capture_default_str();
  c->add_option("--reference-lat", o->reference_lat_deg, "The projection's reference parallel φ₀ [deg]")->capture_default_str();
  c->add_flag("--html", o->html, "Also write hemisphere.html: each team size's first seed replayed on the hemisphere, both methods");
  set_action(*c, [o] { run_hemisphere(*o); }, "internal error");
}

}  // namespace voroswarm::apps
