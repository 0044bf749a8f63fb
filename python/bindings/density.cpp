// Densities φ(q) = w₀ + Σ_k w_k exp(−½ (q − μ_k)ᵀ Σ_k⁻¹ (q − μ_k)) (thesis eq. 2.9) and the exact
// moments of one cell under them.
#include <Eigen/Core>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <vector>

#include "bindings/common.hpp"
#include "voroswarm/density/density.hpp"
#include "voroswarm/density/moments.hpp"

namespace voroswarm::python {

void bind_density(py::module_& m) {
  py::class_<density::Gaussian>(m, "Gaussian", "weight · exp(−½ (q − μ)ᵀ Σ⁻¹ (q − μ)), unnormalised (eq. 2.9).")
      .def(py::init([](std::pair<double, double> mean, double sigma, double weight) {
             return density::Gaussian::isotropic(Vec2(mean.first, mean.second), sigma, weight);
           }),
           py::arg("mean"), py::arg("sigma"), py::arg("weight") = 1.0, "Isotropic: Σ = σ² I, mean (x, y) [m], sigma [m].")
      .def_static("with_covariance",
                  [](std::pair<double, double> mean, const Eigen::Matrix2d& covariance, double weight) {
                    return density::Gaussian::with_covariance(Vec2(mean.first, mean.second), covariance, weight);
                  },
                  py::arg("mean"), py::arg("covariance"), py::arg("weight") = 1.0, "A full 2 × 2 covariance Σ [m²].")
      .def_property_readonly("mean", [](const density::Gaussian& g) { return py::make_tuple(g.mean_W().x(), g.mean_W().y()); }, "μ [m]")
      .def_property_readonly("covariance", &density::Gaussian::covariance, "Σ [m²]")
      .def_property_readonly("weight", &density::Gaussian::weight)
      .def("__repr__", [](const density::Gaussian& g) {
        return "Gaussian(mean=(" + std::to_string(g.mean_W().x()) + ", " + std::to_string(g.mean_W().y()) + "), sigma_max=" +
               std::to_string(g.sigma_max()) + ", weight=" + std::to_string(g.weight()) + ")";
      });

  py::class_<density::Density>(m, "Density", "φ(q): a uniform level w₀ plus Gaussians.")
      .def(py::init([](double uniform, std::vector<density::Gaussian> gaussians) { return density::Density{uniform, std::move(gaussians)}; }),
           py::arg("uniform") = 1.0, py::arg("gaussians") = std::vector<density::Gaussian>{})
      .def_readwrite("uniform", &density::Density::uniform_weight, "w₀")
      .def_readwrite("gaussians", &density::Density::gaussians)
      .def(
          "__call__",
          [](const density::Density& phi, const PositionArray& points) {
            const std::span<const Vec2> q = as_positions(points, "points");
            py::array_t<double> out(static_cast<py::ssize_t>(q.size()));
            double* values = out.mutable_data();
            for (std::size_t k = 0; k < q.size(); ++k) values[k] = phi(q[k]);
            return out;
          },
          py::arg("points"), "φ at each row of an (n, 2) array [m].");

  py::class_<density::CellMoments>(m, "CellMoments", "∫φ, ∫(q − o)φ and ∫‖q − o‖²φ over a cell, about the origin o.")
      .def_property_readonly("origin", [](const density::CellMoments& c) { return py::make_tuple(c.origin_W.x(), c.origin_W.y()); }, "o [m]")
      .def_readonly("mass", &density::CellMoments::mass, "M = ∫ φ [φ·m²]")
      .def_property_readonly("first", [](const density::CellMoments& c) { return py::make_tuple(c.first.x(), c.first.y()); }, "∫ (q − o) φ [φ·m³]")
      .def_readonly("second", &density::CellMoments::second, "∫ ‖q − o‖² φ [φ·m⁴]")
      .def_property_readonly("centroid", [](const density::CellMoments& c) { const Vec2 x = c.centroid_W(); return py::make_tuple(x.x(), x.y()); },
                             "C = o + first / M (eq. 2.7) [m]; meaningful when mass > 0")
      .def("polar_moment_about", [](const density::CellMoments& c, double x, double y) { return c.polar_moment_about(Vec2(x, y)); },
           py::arg("x"), py::arg("y"), "∫ ‖q − z‖² φ about z = (x, y) (eq. 2.5) [φ·m⁴]");

  m.def("moments", [](const geometry::Cell& cell, const density::Density& phi) { return density::cell_moments(cell, phi, true); },
        py::arg("cell"), py::arg("density"),
        "The exact moments of one cell under φ (its arcs integrated exactly; Gaussians by erf and Owen's T).");
}

}  // namespace voroswarm::python
