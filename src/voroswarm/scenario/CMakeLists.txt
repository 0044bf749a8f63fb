voroswarm_module(scenario
  SOURCES key_table.cpp domain_key.cpp mission_keys.cpp hemisphere_keys.cpp rules.cpp scenario_reader.cpp scenario.cpp reference.cpp positions_csv.cpp yaml_reader.cpp
  DEPS voroswarm::geo voroswarm::agent voroswarm::coverage voroswarm::vehicle yaml-cpp
  TESTS test/scenario_test.cpp)
if(TARGET scenario_test)
  target_compile_definitions(scenario_test PRIVATE VOROSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
