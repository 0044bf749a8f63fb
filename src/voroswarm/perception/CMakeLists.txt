find_package(Ceres 2 REQUIRED)

voroswarm_module(perception
  SOURCES camera.cpp observation.cpp triangulation.cpp target_density.cpp
  DEPS voroswarm::density Ceres::ceres
  TESTS test/camera_test.cpp test/triangulation_test.cpp test/target_density_test.cpp)
