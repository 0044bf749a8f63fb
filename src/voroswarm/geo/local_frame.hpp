#pragma once
// Field areas given on the globe (WGS84 latitude and longitude) and the plane the coverage works
// in: a local east-north-up frame about a reference point (GeographicLib's LocalCartesian, exact
// on the WGS84 ellipsoid). The plane is the frame's east–north plane: a point on the ground maps
// to its (east, north), and back to the ground point (height 0 over the ellipsoid) it came from.
#include <memory>
#include <span>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::geo {

/// A point on the globe [deg, deg, m over the WGS84 ellipsoid].
struct GeoPoint {
  double latitude_deg = 0.0, longitude_deg = 0.0, height_m = 0.0;
};

class LocalFrame {
 public:
  /// The ENU frame about `reference`; throws std::invalid_argument unless its latitude is in
  /// [−90, 90] and its longitude in [−180, 180], both finite.
  explicit LocalFrame(const GeoPoint& reference);
  LocalFrame(const LocalFrame& other);
  LocalFrame& operator=(const LocalFrame& other);
  ~LocalFrame();

  const GeoPoint& reference() const { return reference_; }
  /// (east, north) of a point on the ground (its height ignored: the ground point below it) [m].
  Vec2 to_plane(double latitude_deg, double longitude_deg) const;
  /// The ground point (height 0) whose to_plane is p_W.
  GeoPoint to_globe(const Vec2& p_W) const;

 private:
  struct Impl;
  GeoPoint reference_;
  std::unique_ptr<Impl> impl_;
};

/// The mean of the vertices' latitudes and longitudes: a reference for a field polygon that
/// keeps every vertex close (longitudes unwrapped across ±180° first).
GeoPoint centre_of(std::span<const GeoPoint> vertices);

/// The area of a polygon on the WGS84 ellipsoid, its edges geodesics [m²] (GeographicLib's
/// PolygonArea): the independent measure of a mapped field polygon.
double geodesic_area_m2(std::span<const GeoPoint> vertices);

}  // namespace voroswarm::geo
