voroswarm_module(sim
  SOURCES scenario.cpp
  DEPS voroswarm::coverage yaml-cpp
  TESTS test/scenario_test.cpp)
