// Domains and cells: geometry::ConvexPolygon as Domain, geometry::Cell as Cell, and the team's
// cells of an array of positions in one call.
#include <pybind11/stl.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "bindings/common.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"
#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm::python {

void bind_geometry(py::module_& m) {
  m.attr("UNLIMITED_RANGE") = geometry::kUnlimitedRange;
  m.attr("DOMAIN_EDGE") = geometry::kDomainEdge;
  m.attr("ARC_PIECE") = geometry::kArcPiece;

  py::class_<geometry::ConvexPolygon>(m, "Domain", "A convex polygon Q in the world frame [m], counter-clockwise.")
      .def(py::init([](const PositionArray& vertices) { return geometry::ConvexPolygon::from_vertices(as_positions(vertices, "vertices")); }),
           py::arg("vertices"), "From the vertices, an (n, 2) array [m]; raises ValueError unless they make a convex polygon.")
      .def_static("rectangle", &geometry::ConvexPolygon::rectangle, py::arg("x0"), py::arg("y0"), py::arg("x1"), py::arg("y1"),
                  "The rectangle [x0, x1] × [y0, y1] [m].")
      .def_static("square", [](double side) { return geometry::ConvexPolygon::rectangle(0.0, 0.0, side, side); }, py::arg("side"),
                  "The square [0, side]² [m].")
      .def_property_readonly("vertices", [](const geometry::ConvexPolygon& q) { return positions_array(q.vertices()); },
                             "The vertices, counter-clockwise, (n, 2) [m].")
      .def_property_readonly("area", &geometry::ConvexPolygon::area, "[m²]")
      .def_property_readonly("centroid", [](const geometry::ConvexPolygon& q) { const Vec2 c = q.centroid(); return py::make_tuple(c.x(), c.y()); },
                             "The area centroid (x, y) [m].")
      .def("contains", [](const geometry::ConvexPolygon& q, double x, double y) { return q.contains(Vec2(x, y)); }, py::arg("x"), py::arg("y"),
           "Whether (x, y) [m] lies in the closed polygon.")
      .def("__repr__", [](const geometry::ConvexPolygon& q) { return "Domain(" + std::to_string(q.size()) + " vertices, area " + std::to_string(q.area()) + " m²)"; });

  py::class_<geometry::Cell>(m, "Cell",
                             "A cell V_i ∩ Q ∩ B(p_i, r) (thesis eq. 4.23): straight pieces and arcs of the circle of radius r "
                             "around p_i, counter-clockwise; piece k runs from vertices[k] to vertices[k + 1].")
      .def_property_readonly("center", [](const geometry::Cell& c) { return py::make_tuple(c.center_W.x(), c.center_W.y()); }, "p_i [m]")
      .def_readonly("radius", &geometry::Cell::radius_m, "r [m]; infinite for a plain Voronoi cell")
      .def_readonly("full_disk", &geometry::Cell::full_disk, "The boundary is the whole circle (no vertices).")
      .def_property_readonly("vertices", [](const geometry::Cell& c) { return positions_array(c.vertices_W); }, "(k, 2) [m]")
      .def_property_readonly("labels", [](const geometry::Cell& c) { return py::array_t<std::int32_t>(static_cast<py::ssize_t>(c.labels.size()), c.labels.data()); },
                             "Per piece: the neighbour's index whose bisector it lies on, DOMAIN_EDGE, or ARC_PIECE.")
      .def_property_readonly("empty", &geometry::Cell::empty, "The cell is empty (its agent outside Q or behind its neighbours).")
      .def("outline", [](const geometry::Cell& c, double max_step) { return positions_array(geometry::outline(c, max_step)); }, py::arg("max_step") = 0.05,
           "The boundary as an (m, 2) polyline, arcs by points at most max_step [rad] apart (for plotting).");

  m.def(
      "cells",
      [](const PositionArray& positions, const geometry::ConvexPolygon& domain, double range) {
        const std::span<const Vec2> p = as_positions(positions, "positions");
        std::vector<geometry::Cell> cells;
        {
          py::gil_scoped_release release;
          geometry::build_team_cells(domain, p, range, cells);
        }
        return cells;
      },
      py::arg("positions"), py::arg("domain"), py::arg("range") = geometry::kUnlimitedRange,
      "Every agent's cell V_i ∩ Q ∩ B(p_i, r) from the positions of the whole team, an (n, 2) array [m], r = range [m] "
      "(default unlimited: the Voronoi cells in Q). Labels of bisectors are indices into positions.");
}

}  // namespace voroswarm::python
