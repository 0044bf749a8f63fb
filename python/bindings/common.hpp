#pragma once
// What the binding files share: NumPy views of position arrays, and the conversions of Vec2.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <span>
#include <string>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::python {

namespace py = pybind11;

/// A C-contiguous float64 array of shape (n, 2).
using PositionArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The rows of an (n, 2) array as n Vec2, without a copy (Vec2 is two packed doubles).
inline std::span<const Vec2> as_positions(const PositionArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error(std::string(name) + ": expected an array of shape (n, 2), got " + std::to_string(a.ndim()) + " dimensions");
  static_assert(sizeof(Vec2) == 2 * sizeof(double));
  return {reinterpret_cast<const Vec2*>(a.data()), static_cast<std::size_t>(a.shape(0))};
}

/// A new (n, 2) array.
inline py::array_t<double> new_positions(std::size_t n) {
  return py::array_t<double>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(2)});
}

/// The points as a new (n, 2) array.
inline py::array_t<double> positions_array(std::span<const Vec2> p) {
  py::array_t<double> out = new_positions(p.size());
  std::copy_n(reinterpret_cast<const double*>(p.data()), 2 * p.size(), out.mutable_data());
  return out;
}

/// Bindings of each part, called by the module.
void bind_geometry(py::module_& m);
void bind_geo(py::module_& m);
void bind_density(py::module_& m);
void bind_coverage(py::module_& m);
void bind_scenario(py::module_& m);
void bind_sphere(py::module_& m);
void bind_perception(py::module_& m);
void bind_simulation(py::module_& m);

}  // namespace voroswarm::python
