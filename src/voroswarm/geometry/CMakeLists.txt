voroswarm_module(geometry
  SOURCES number_text.cpp convex_polygon.cpp limited_cell.cpp internal/clip_polygon.cpp spatial_grid.cpp team_cells.cpp
          proximity_graph.cpp
  DEPS voroswarm::parallel Eigen3::Eigen
  TESTS test/convex_polygon_test.cpp test/limited_cell_test.cpp test/small_sort_test.cpp test/team_cells_test.cpp
        test/voronoi_crosscheck_test.cpp
  TEST_DEPS Boost::boost)
