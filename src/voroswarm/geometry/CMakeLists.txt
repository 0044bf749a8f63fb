voroswarm_module(geometry
  SOURCES number_text.cpp convex_polygon.cpp limited_cell.cpp internal/clip_polygon.cpp spatial_grid.cpp team_cells.cpp
          proximity_graph.cpp sphere/spherical_polygon.cpp sphere/spherical_cell.cpp sphere/sphere_team_cells.cpp
          sphere/sphere_sweep.cpp sphere/spherical_cap.cpp hilbert_curve.cpp
  DEPS voroswarm::parallel Eigen3::Eigen
  TESTS test/convex_polygon_test.cpp test/limited_cell_test.cpp test/small_sort_test.cpp test/team_cells_test.cpp
        test/voronoi_crosscheck_test.cpp test/spherical_polygon_test.cpp test/spherical_cap_test.cpp
        test/hilbert_curve_test.cpp test/number_text_test.cpp
  TEST_DEPS Boost::boost)

# Spherical cells against an independent construction: the 3-D convex hull of the sites (CGAL).
if(VOROSWARM_BUILD_TESTS)
  find_package(CGAL REQUIRED)
  add_executable(sphere_hull_test test/sphere_hull_test.cpp)
  target_link_libraries(sphere_hull_test PRIVATE voroswarm_geometry CGAL::CGAL GTest::gtest_main)
  voroswarm_warnings(sphere_hull_test)
  target_compile_options(sphere_hull_test PRIVATE -Wno-conversion -Wno-shadow)  # CGAL's headers
  gtest_discover_tests(sphere_hull_test DISCOVERY_TIMEOUT 60)
endif()
