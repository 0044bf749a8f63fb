// Fields on the globe: the local east-north frame about a reference (geo/local_frame.hpp), for
// arrays of points.
#include "bindings/common.hpp"
#include "voroswarm/geo/local_frame.hpp"

namespace voroswarm::python {

void bind_geo(py::module_& m) {
  py::class_<geo::LocalFrame>(m, "LocalFrame",
                              "The local east-north-up frame about a reference point on the WGS84 ellipsoid (GeographicLib): "
                              "ground points to (east, north) [m] and back.")
      .def(py::init([](double latitude, double longitude) { return geo::LocalFrame(geo::GeoPoint{latitude, longitude, 0.0}); }),
           py::arg("latitude"), py::arg("longitude"), "The reference [deg].")
      .def_property_readonly("reference", [](const geo::LocalFrame& f) { return py::make_tuple(f.reference().latitude_deg, f.reference().longitude_deg); },
                             "(latitude, longitude) [deg]")
      .def("to_plane", [](const geo::LocalFrame& f, const PositionArray& lat_lon) {
             const std::span<const Vec2> g = as_positions(lat_lon, "lat_lon");
             py::array_t<double> out = new_positions(g.size());
             auto v = out.mutable_unchecked<2>();
             for (std::size_t k = 0; k < g.size(); ++k) {
               const Vec2 p = f.to_plane(g[k].x(), g[k].y());
               v(k, 0) = p.x(), v(k, 1) = p.y();
             }
             return out;
           }, py::arg("lat_lon"), "(n, 2) rows of [latitude, longitude] [deg] to (n, 2) rows of [east, north] [m].")
      .def("to_globe", [](const geo::LocalFrame& f, const PositionArray& east_north) {
             const std::span<const Vec2> p = as_positions(east_north, "east_north");
             py::array_t<double> out = new_positions(p.size());
             auto v = out.mutable_unchecked<2>();
             for (std::size_t k = 0; k < p.size(); ++k) {
               const geo::GeoPoint g = f.to_globe(p[k]);
               v(k, 0) = g.latitude_deg, v(k, 1) = g.longitude_deg;
             }
             return out;
           }, py::arg("east_north"), "(n, 2) rows of [east, north] [m] to the ground points' [latitude, longitude] [deg].");
}

}  // namespace voroswarm::python
