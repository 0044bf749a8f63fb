voroswarm_module(sim
  SOURCES radio.cpp uplink.cpp spawn.cpp detector.cpp simulation.cpp hemisphere_observer.cpp run.cpp journaled_crew.cpp
  DEPS voroswarm::agent voroswarm::scenario voroswarm::coverage voroswarm::vehicle
  TESTS test/random_test.cpp test/radio_test.cpp test/spawn_test.cpp test/simulation_test.cpp test/oscillation_test.cpp test/one_rule_test.cpp test/steady_state_test.cpp test/tracking_test.cpp test/safety_test.cpp test/formation_test.cpp test/perception_test.cpp test/hemisphere_mission_test.cpp test/journaled_crew_test.cpp)
if(TARGET sim_test)
  target_compile_definitions(sim_test PRIVATE VOROSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
