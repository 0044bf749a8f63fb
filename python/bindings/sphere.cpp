// Coverage of a sphere around an object (thesis 5.2.3, Algorithm 2), for arrays of unit
// directions: the cells' moments, projected centroids, H (5.4) and E_CVT, and Lloyd's step.
#include <pybind11/stl.h>

#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "bindings/common.hpp"
#include "voroswarm/coverage/sphere/sphere_coverage.hpp"

namespace voroswarm::python {
namespace {

namespace cs = coverage::sphere;

std::span<const Vec3> as_directions(const py::array_t<double, py::array::c_style | py::array::forcecast>& a, std::vector<Vec3>& store) {
  if (a.ndim() != 2 || a.shape(1) != 3) throw py::value_error("sites: expected an array of shape (n, 3) of unit directions");
  const auto v = a.unchecked<2>();
  store.clear();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const Vec3 d(v(i, 0), v(i, 1), v(i, 2));
    if (!(d.norm() > 0.0) || !d.allFinite()) throw py::value_error("sites: row " + std::to_string(i) + " is not a direction");
    store.push_back(d.normalized());
  }
  return store;
}

py::array_t<double> directions_array(const std::vector<Vec3>& d) {
  py::array_t<double> out({static_cast<py::ssize_t>(d.size()), static_cast<py::ssize_t>(3)});
  auto v = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < d.size(); ++i)
    for (int k = 0; k < 3; ++k) v(i, k) = d[i][k];
  return out;
}

struct SphereProblem {
  std::optional<geometry::sphere::SphericalPolygon> domain;
  density::sphere::SphericalDensity density;
  cs::SphereCoverageProblem problem;
};

SphereProblem problem_of(const density::sphere::SphericalDensity& density, const std::optional<std::vector<double>>& pole,
                         double min_elevation, const std::string& method, int subdivisions) {
  SphereProblem p;
  p.density = density;
  if (pole) {
    if (pole->size() != 3) throw py::value_error("hemisphere: expected the pole as (x, y, z)");
    p.domain = geometry::sphere::SphericalPolygon::hemisphere(Vec3((*pole)[0], (*pole)[1], (*pole)[2]).normalized());
  }
  if (method != "exact" && method != "vertex_mean") throw py::value_error("method: expected 'exact' or 'vertex_mean', got '" + method + "'");
  if (subdivisions < 0 || subdivisions > 8) throw py::value_error("subdivisions: expected 0 to 8");
  if (!(min_elevation >= 0.0 && min_elevation < 0.5 * std::numbers::pi)) throw py::value_error("min_elevation: expected an angle in [0, π/2)");
  if (min_elevation > 0.0 && !pole) throw py::value_error("min_elevation: applies within a hemisphere; give its pole");
  p.problem = cs::SphereCoverageProblem{p.domain ? &*p.domain : nullptr, &p.density, subdivisions,
                                        method == "exact" ? cs::CentroidMethod::exact : cs::CentroidMethod::vertex_mean};
  if (min_elevation > 0.0)
    p.problem.cap = geometry::sphere::SphericalCap{Vec3((*pole)[0], (*pole)[1], (*pole)[2]).normalized(), std::sin(min_elevation)};
  return p;
}

}  // namespace

void bind_sphere(py::module_& m) {
  py::class_<density::sphere::GeodesicGaussian>(m, "GeodesicGaussian", "w exp(−d(q, μ)² / (2σ²)) on the unit sphere, d the geodesic distance (eq. 5.8).")
      .def(py::init([](const std::vector<double>& mean, double sigma, double weight) {
             if (mean.size() != 3) throw py::value_error("mean: expected a direction (x, y, z)");
             return density::sphere::GeodesicGaussian{Vec3(mean[0], mean[1], mean[2]).normalized(), sigma, weight};
           }),
           py::arg("mean"), py::arg("sigma"), py::arg("weight") = 1.0, "mean: a direction; sigma [rad]");
  py::class_<density::sphere::SphericalDensity>(m, "SphericalDensity", "φ on the unit sphere: a uniform level plus geodesic Gaussians.")
      .def(py::init([](double uniform, std::vector<density::sphere::GeodesicGaussian> g) { return density::sphere::SphericalDensity{uniform, std::move(g)}; }),
           py::arg("uniform") = 1.0, py::arg("gaussians") = std::vector<density::sphere::GeodesicGaussian>{});

  m.def(
      "sphere_coverage",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& sites, const density::sphere::SphericalDensity& density,
         std::optional<std::vector<double>> hemisphere, const std::string& method, int subdivisions, double min_elevation) {
        std::vector<Vec3> store;
        const std::span<const Vec3> s = as_directions(sites, store);
        const SphereProblem p = problem_of(density, hemisphere, min_elevation, method, subdivisions);
        cs::SphereCoverage c;
        {
          py::gil_scoped_release release;
          cs::evaluate(s, p.problem, c);
        }
        py::array_t<double> mass(static_cast<py::ssize_t>(c.moments.size()));
        for (std::size_t i = 0; i < c.moments.size(); ++i) mass.mutable_data()[i] = c.moments[i].mass;
        py::dict out;
        out["H"] = c.H, out["cvt_error"] = c.cvt_error, out["centroids"] = directions_array(c.centroids), out["mass"] = mass;
        return out;
      },
      py::arg("sites"), py::arg("density") = density::sphere::SphericalDensity{}, py::arg("hemisphere") = std::nullopt,
      py::arg("method") = "exact", py::arg("subdivisions") = 4, py::arg("min_elevation") = 0.0,
      "On the unit sphere (R = 1: H scales by R⁴, distances by R): the sites' spherical Voronoi cells, within the hemisphere "
      "about `hemisphere` (a pole) if given, above `min_elevation` [rad] over its rim; a dict of H (eq. 5.4, chord distance), cvt_error (5.14), centroids (n, 3) and "
      "mass (n,). method: 'exact' (eqs. 5.5–5.6, Gaussians by 4^subdivisions triangles per fan triangle) or 'vertex_mean' (5.7).");
  m.def(
      "sphere_lloyd_step",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& sites, const density::sphere::SphericalDensity& density,
         std::optional<std::vector<double>> hemisphere, double step, const std::string& method, int subdivisions, double min_elevation) {
        std::vector<Vec3> store;
        const std::span<const Vec3> s = as_directions(sites, store);
        const SphereProblem p = problem_of(density, hemisphere, min_elevation, method, subdivisions);
        cs::SphereCoverage c;
        std::vector<Vec3> moved;
        {
          py::gil_scoped_release release;
          cs::evaluate(s, p.problem, c);
          moved = cs::lloyd_step(s, c, step);
        }
        return directions_array(moved);
      },
      py::arg("sites"), py::arg("density") = density::sphere::SphericalDensity{}, py::arg("hemisphere") = std::nullopt,
      py::arg("step") = 1.0, py::arg("method") = "exact", py::arg("subdivisions") = 4, py::arg("min_elevation") = 0.0,
      "Algorithm 2: each site moved along its great circle the fraction `step` of the way to its projected centroid.");
}

}  // namespace voroswarm::python
