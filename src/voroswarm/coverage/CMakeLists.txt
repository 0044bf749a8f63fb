voroswarm_module(coverage
  SOURCES control_law.cpp agent_step.cpp metrics.cpp sphere/sphere_coverage.cpp sphere/hemisphere_step.cpp sphere/planar_projection.cpp
  DEPS voroswarm::density voroswarm::geometry
  TESTS test/control_law_test.cpp test/metrics_test.cpp test/sphere_coverage_test.cpp test/hemisphere_step_test.cpp)
