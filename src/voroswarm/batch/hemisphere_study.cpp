#include "voroswarm/batch/hemisphere_study.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>

#include "voroswarm/coverage/sphere/planar_projection.hpp"
#include "voroswarm/coverage/sphere/sphere_coverage.hpp"
#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/report/svg.hpp"

namespace voroswarm::batch {
namespace {

// Uniform on the upper hemisphere, from its own stream per (team size, seed).
std::vector<Vec3> random_start(int drones, int seed) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(drones) * 1000003u + static_cast<std::uint64_t>(seed));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> out;
  for (int i = 0; i < drones; ++i) {
    const double z = u(rng), lon = 2.0 * std::numbers::pi * u(rng), r = std::sqrt(1.0 - z * z);  // z uniform: area-uniform
    out.emplace_back(r * std::cos(lon), r * std::sin(lon), z);
  }
  return out;
}

}  // namespace

void HemisphereStudy::validate() const {
  if (drones.empty()) throw std::invalid_argument("drones: expected at least one team size");
  for (const int n : drones)
    if (n < 1) throw std::invalid_argument("drones: expected team sizes >= 1, got " + std::to_string(n));
  if (seeds < 1) throw std::invalid_argument("seeds: expected a whole number >= 1, got " + std::to_string(seeds));
  if (iterations < 0) throw std::invalid_argument("iterations: expected a whole number >= 0, got " + std::to_string(iterations));
  if (!(radius_m > 0.0 && std::isfinite(radius_m))) throw std::invalid_argument("radius: expected a finite number > 0, got " + format_number(radius_m));
  if (subdivisions < 0 || subdivisions > 8) throw std::invalid_argument("subdivisions: expected 0 to 8, got " + std::to_string(subdivisions));
  if (!(std::abs(reference_lat_rad) < 0.5 * std::numbers::pi))
    throw std::invalid_argument("reference_lat: expected a latitude inside (-90°, 90°), got " + format_number(reference_lat_rad) + " rad");
  for (const density::sphere::GeodesicGaussian& g : density.gaussians)
    if (!(g.sigma_rad > 0.0 && std::isfinite(g.sigma_rad))) throw std::invalid_argument("sigma: expected a finite angle > 0, got " + format_number(g.sigma_rad));
}

namespace {

// One seeded Lloyd run of a method: on_iterate(iteration, sites, coverage) at the start and after
// each step, the coverage evaluated on the true spherical cells.
template <class OnIterate>
void run_lloyd(const HemisphereStudy& study, const std::string& method, int drones, int seed, OnIterate&& on_iterate) {
  const geometry::sphere::SphericalPolygon up = geometry::sphere::SphericalPolygon::hemisphere(Vec3::UnitZ());
  const coverage::sphere::SphereCoverageProblem problem{&up, &study.density, study.subdivisions};
  const coverage::sphere::EquirectangularMap map{study.reference_lat_rad, 0.0};
  coverage::sphere::SphereCoverage c;
  std::vector<Vec3> sites = random_start(drones, seed);
  for (int it = 0;; ++it) {
    coverage::sphere::evaluate(sites, problem, c);
    on_iterate(it, sites, c);
    if (it == study.iterations) break;
    sites = method == "intrinsic" ? coverage::sphere::lloyd_step(sites, c)
                                  : coverage::sphere::projected_lloyd_step(sites, map, study.density, study.subdivisions);
  }
}

// A spherical polygon's outline with its great-circle edges in pieces of at most 2°.
std::vector<Vec3> arc_outline(const geometry::sphere::SphericalPolygon& polygon, double radius) {
  std::vector<Vec3> out;
  const std::size_t n = polygon.vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& a = polygon.vertices[k];
    const Vec3& b = polygon.vertices[(k + 1) % n];
    const double angle = geometry::sphere::geodesic_distance(a, b);
    const int pieces = std::max(1, static_cast<int>(std::ceil(angle / (std::numbers::pi / 90.0))));
    for (int j = 0; j < pieces; ++j) {  // slerp; an edge is shorter than π
      const double f = static_cast<double>(j) / pieces;
      const Vec3 p = angle > 1e-12 ? (std::sin((1 - f) * angle) * a + std::sin(f * angle) * b) / std::sin(angle) : a;
      out.push_back(radius * p.normalized());
    }
  }
  return out;
}

}  // namespace

std::vector<HemisphereSample> run_hemisphere_study(const HemisphereStudy& study) {
  study.validate();
  const double r2 = study.radius_m * study.radius_m;
  std::vector<HemisphereSample> out;
  for (const char* method : {"intrinsic", "projection"})
    for (const int n : study.drones)
      for (int seed = 1; seed <= study.seeds; ++seed)
        run_lloyd(study, method, n, seed, [&](int it, const std::vector<Vec3>&, const coverage::sphere::SphereCoverage& c) {
          out.push_back({method, n, seed, it, c.H * r2 * r2, c.cvt_error * study.radius_m});
        });
  return out;
}

std::vector<report::ReplayRun> hemisphere_replays(const HemisphereStudy& study, int seed) {
  study.validate();
  const double R = study.radius_m, r2 = R * R;
  std::vector<report::ReplayRun> out;
  for (const int n : study.drones)
    for (const char* method : {"intrinsic", "projection"}) {
      report::ReplayRun& r = out.emplace_back();
      r.name = std::to_string(n) + " drones, " + method + (std::string(method) == "intrinsic" ? " (spherical cells)" : " (planar projection)") +
               ", seed " + std::to_string(seed);
      r.surface = report::ReplayRun::Surface::hemisphere;
      r.time_label = "Lloyd iteration";
      r.radius_m = R;
      r.sphere_densities = {study.density};
      report::ReplaySeries H{"H [φ·m⁴] (eq. 5.4)", {}}, cvt{"E_CVT [m] (eqs. 5.13–5.14)", {}};
      run_lloyd(study, method, n, seed, [&](int it, const std::vector<Vec3>& sites, const coverage::sphere::SphereCoverage& c) {
        r.t.push_back(it);
        r.positions_W.emplace_back();
        for (const Vec3& p : sites) r.positions_W.back().push_back(R * p);
        r.cells_W.emplace_back();
        for (const geometry::sphere::SphericalCell& cell : c.cells) r.cells_W.back().push_back(arc_outline(cell.polygon, R));
        r.density_of_frame.push_back(0);
        r.metrics_t.push_back(it);
        H.values.push_back(c.H * r2 * r2), cvt.values.push_back(c.cvt_error * R);
      });
      r.metrics = {std::move(H), std::move(cvt)};
    }
  return out;
}

void write_hemisphere_csv(std::ostream& out, const std::vector<HemisphereSample>& samples) {
  out << "method,drones,seed,iteration,H,cvt_error\n";
  for (const HemisphereSample& s : samples)
    out << s.method << ',' << s.drones << ',' << s.seed << ',' << s.iteration << ',' << format_number(s.H) << ','
        << format_number(s.cvt_error_m) << '\n';
}

std::map<std::pair<std::string, int>, std::vector<HemisphereStats>> hemisphere_summary(const std::vector<HemisphereSample>& samples) {
  std::map<std::pair<std::string, int>, std::vector<std::vector<const HemisphereSample*>>> runs;  // per iteration, over seeds
  for (const HemisphereSample& s : samples) {
    auto& per_iteration = runs[{s.method, s.drones}];
    if (per_iteration.size() <= static_cast<std::size_t>(s.iteration)) per_iteration.resize(static_cast<std::size_t>(s.iteration) + 1);
    per_iteration[static_cast<std::size_t>(s.iteration)].push_back(&s);
  }
  std::map<std::pair<std::string, int>, std::vector<HemisphereStats>> out;
  std::vector<double> H, cvt;
  for (const auto& [key, per_iteration] : runs)
    for (const auto& seeds : per_iteration) {
      H.clear(), cvt.clear();
      for (const HemisphereSample* s : seeds) H.push_back(s->H), cvt.push_back(s->cvt_error_m);
      out[key].push_back({mean_and_spread(H), mean_and_spread(cvt)});
    }
  return out;
}

std::string hemisphere_svg(const std::vector<HemisphereSample>& samples, const std::string& title) {
  const auto summary = hemisphere_summary(samples);
  const double w = 900, h = 300;
  report::SvgDocument doc(w, 40 + 2 * h);
  doc.text(w / 2, 20, title, 15, "middle");
  for (int panel = 0; panel < 2; ++panel) {
    report::Chart chart;
    chart.title = panel == 0 ? "Coverage cost H (eq. 5.4), measured on the spherical cells" : "CVT error E_CVT (eqs. 5.13–5.14)";
    chart.x_label = "Lloyd iteration";
    chart.y_label = panel == 0 ? "H [φ·m⁴]" : "E_CVT [m]";
    std::size_t colour = 0;
    for (const auto& [key, per_iteration] : summary) {
      report::Series s;
      s.label = key.first + ", " + std::to_string(key.second) + " drones (mean ± std)";
      s.color = report::palette_color(colour++);
      for (std::size_t it = 0; it < per_iteration.size(); ++it) {
        const MeanSpread& m = panel == 0 ? per_iteration[it].H : per_iteration[it].cvt_error_m;
        s.x.push_back(static_cast<double>(it)), s.y.push_back(m.mean);
        s.band_lo.push_back(m.mean - m.spread), s.band_hi.push_back(m.mean + m.spread);
      }
      chart.series.push_back(std::move(s));
    }
    chart.legend = panel == 1;
    doc.chart(chart, 0, 30 + panel * h, w, h);
  }
  return doc.str();
}

}  // namespace voroswarm::batch
