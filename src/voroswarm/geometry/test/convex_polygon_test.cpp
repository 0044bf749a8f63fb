#include "voroswarm/geometry/convex_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace voroswarm::geometry {
namespace {

std::string error_of(std::initializer_list<Vec2> vertices) {
  std::vector<Vec2> v(vertices);
  try {
    ConvexPolygon::from_vertices(v);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ConvexPolygon, NormalisesClockwiseInputToCounterClockwise) {
  const std::vector<Vec2> cw = {{0, 0}, {0, 2}, {3, 2}, {3, 0}};
  const auto q = ConvexPolygon::from_vertices(cw);
  EXPECT_DOUBLE_EQ(q.area(), 6.0);
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_GT(cross(q.next_vertex(k) - q.vertex(k), Vec2(1.5, 1) - q.vertex(k)), 0.0);
}

TEST(ConvexPolygon, DropsRepeatedAndCollinearVertices) {
  const std::vector<Vec2> v = {{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}};
  const auto q = ConvexPolygon::from_vertices(v);
  EXPECT_EQ(q.size(), 4u);
  EXPECT_DOUBLE_EQ(q.area(), 4.0);
}

TEST(ConvexPolygon, RejectsBadInputNamingTheVertex) {
  EXPECT_NE(error_of({{0, 0}, {1, 0}}).find("at least 3 distinct vertices"), std::string::npos);
  EXPECT_NE(error_of({{0, 0}, {1, 0}, {1, 0}, {0, 0}}).find("at least 3"), std::string::npos);
  EXPECT_NE(error_of({{0, 0}, {1, 0}, {2, 0}}).find("collinear"), std::string::npos);
  EXPECT_NE(error_of({{0, 0}, {4, 0}, {1, 1}, {0, 4}}).find("vertex 2 (1, 1) makes a reflex turn"), std::string::npos);
  EXPECT_NE(error_of({{0, 0}, {NAN, 0}, {0, 1}}).find("vertex 1"), std::string::npos);
  // Pentagram: every turn has the same sign, but it winds twice.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) star.emplace_back(std::cos(k * 4 * M_PI / 5), std::sin(k * 4 * M_PI / 5));
  try {
    ConvexPolygon::from_vertices(star);
    FAIL() << "pentagram accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("simple"), std::string::npos) << e.what();
  }
}

TEST(ConvexPolygon, SignedDistanceOfSquare) {
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  EXPECT_DOUBLE_EQ(q.signed_distance({2, 5}), 2.0);
  EXPECT_DOUBLE_EQ(q.signed_distance({5, 5}), 5.0);
  EXPECT_DOUBLE_EQ(q.signed_distance({12, 5}), -2.0);
  EXPECT_TRUE(q.contains({10, 10}));
}

}  // namespace
}  // namespace voroswarm::geometry
