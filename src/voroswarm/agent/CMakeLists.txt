voroswarm_module(agent
  SOURCES mission.cpp hemisphere.cpp heading.cpp safety_filter.cpp cluster.cpp target_tracker.cpp agent.cpp
  DEPS voroswarm::coverage voroswarm::qp voroswarm::perception
  TESTS test/agent_test.cpp test/inbox_test.cpp test/safety_filter_test.cpp test/cluster_test.cpp test/target_tracker_test.cpp test/hemisphere_test.cpp)
