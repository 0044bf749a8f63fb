voroswarm_module(scenario
  SOURCES scenario.cpp simulation_scenario.cpp vehicle_scenario.cpp positions_csv.cpp yaml_reader.cpp number_text.cpp
  DEPS voroswarm::agent voroswarm::coverage voroswarm::vehicle yaml-cpp
  TESTS test/scenario_test.cpp)
