// Multi-view triangulation (thesis eq. 4.6) from arrays of sensor positions and bearings.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings/common.hpp"
#include "voroswarm/perception/triangulation.hpp"

namespace voroswarm::python {

void bind_perception(py::module_& m) {
  m.def(
      "triangulate",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& sensors,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& bearings, std::optional<std::vector<double>> times, double now,
         double bearing_sigma, double sensor_sigma, double robust_scale, double window) {
        if (sensors.ndim() != 2 || sensors.shape(1) != 3) throw py::value_error("sensors: expected an array of shape (n, 3) [m]");
        if (bearings.ndim() != 2 || bearings.shape(1) != 2 || bearings.shape(0) != sensors.shape(0))
          throw py::value_error("bearings: expected an array of shape (n, 2), [azimuth, elevation] [rad] per sensor");
        if (times && static_cast<py::ssize_t>(times->size()) != sensors.shape(0)) throw py::value_error("times: expected one per sensor");
        const auto p = sensors.unchecked<2>();
        const auto b = bearings.unchecked<2>();
        std::vector<perception::Observation> views;
        for (py::ssize_t i = 0; i < sensors.shape(0); ++i)
          views.push_back(perception::Observation{Vec3(p(i, 0), p(i, 1), p(i, 2)), perception::Bearing{b(i, 0), b(i, 1)},
                                                  times ? (*times)[static_cast<std::size_t>(i)] : now});
        perception::TriangulationConfig config;
        config.bearing_sigma_rad = bearing_sigma, config.sensor_sigma_m = sensor_sigma;
        config.robust_scale_rad = robust_scale, config.max_age_s = window;
        config.validate();
        perception::Triangulator triangulator;
        const perception::Triangulation t = triangulator.solve(views, now, config);
        py::dict out;
        out["status"] = perception::to_string(t.status);
        out["x"] = Eigen::Vector3d(t.x_W);
        out["covariance"] = Eigen::Matrix3d(t.covariance_m2);
        out["residual_rms"] = t.residual_rms_rad, out["views"] = t.views, out["inliers"] = t.inliers;
        return out;
      },
      py::arg("sensors"), py::arg("bearings"), py::arg("times") = std::nullopt, py::arg("now") = 0.0, py::arg("bearing_sigma") = 0.005,
      py::arg("sensor_sigma") = 0.0, py::arg("robust_scale") = 0.05, py::arg("window") = 1.0,
      "The target seen from sensors (n, 3) [m] at bearings (n, 2) [azimuth, elevation] [rad] (eq. 4.4), by Levenberg–Marquardt "
      "with a Cauchy loss (eq. 4.6). A dict: status ('ok', 'too_few_views', 'zenith', 'near_parallel', 'behind', "
      "'no_convergence'), x (3,) [m], covariance (3, 3) [m²], residual_rms [rad], views, inliers (docs/perception.md).");
}

}  // namespace voroswarm::python
