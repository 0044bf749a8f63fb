#include "voroswarm/geo/local_frame.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/PolygonArea.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::geo {

struct LocalFrame::Impl {
  GeographicLib::LocalCartesian enu;
};

LocalFrame::LocalFrame(const GeoPoint& reference) : reference_(reference) {
  if (!(std::abs(reference.latitude_deg) <= 90.0))
    throw std::invalid_argument("reference latitude: expected degrees in [-90, 90], got " + format_number(reference.latitude_deg));
  if (!(std::abs(reference.longitude_deg) <= 180.0))
    throw std::invalid_argument("reference longitude: expected degrees in [-180, 180], got " + format_number(reference.longitude_deg));
  if (!std::isfinite(reference.height_m)) throw std::invalid_argument("reference height: expected a finite number");
  impl_ = std::make_unique<Impl>(Impl{GeographicLib::LocalCartesian(reference.latitude_deg, reference.longitude_deg, reference.height_m)});
}

LocalFrame::LocalFrame(const LocalFrame& other) : reference_(other.reference_), impl_(std::make_unique<Impl>(*other.impl_)) {}
LocalFrame& LocalFrame::operator=(const LocalFrame& other) {
  reference_ = other.reference_;
  impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
LocalFrame::~LocalFrame() = default;

Vec2 LocalFrame::to_plane(double latitude_deg, double longitude_deg) const {
  double x = 0.0, y = 0.0, z = 0.0;
  impl_->enu.Forward(latitude_deg, longitude_deg, 0.0, x, y, z);
  return {x, y};
}

GeoPoint LocalFrame::to_globe(const Vec2& p_W) const {
  // The ground point over (east, north): below the plane by the ellipsoid's drop, found by moving
  // along the frame's up axis until the height is 0 (a few Newton steps: up there is within the
  // angle d/R of the local vertical, so each step leaves a relative error of about (d/R)²).
  double z = 0.0, latitude = 0.0, longitude = 0.0, height = 0.0;
  for (int k = 0; k < 4; ++k) {
    impl_->enu.Reverse(p_W.x(), p_W.y(), z, latitude, longitude, height);
    z -= height;
  }
  impl_->enu.Reverse(p_W.x(), p_W.y(), z, latitude, longitude, height);
  return {latitude, longitude, 0.0};
}

GeoPoint centre_of(std::span<const GeoPoint> vertices) {
  if (vertices.empty()) throw std::invalid_argument("centre_of: no vertices");
  double latitude = 0.0, longitude = 0.0;
  const double first = vertices.front().longitude_deg;
  for (const GeoPoint& v : vertices) {
    latitude += v.latitude_deg;
    longitude += first + std::remainder(v.longitude_deg - first, 360.0);
  }
  const auto n = static_cast<double>(vertices.size());
  return {latitude / n, std::remainder(longitude / n, 360.0), 0.0};
}

double geodesic_area_m2(std::span<const GeoPoint> vertices) {
  GeographicLib::PolygonArea polygon(GeographicLib::Geodesic::WGS84());
  for (const GeoPoint& v : vertices) polygon.AddPoint(v.latitude_deg, v.longitude_deg);
  double perimeter = 0.0, area = 0.0;
  polygon.Compute(false, true, perimeter, area);
  return std::abs(area);
}

}  // namespace voroswarm::geo
