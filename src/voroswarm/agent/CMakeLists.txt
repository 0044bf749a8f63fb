voroswarm_module(agent
  SOURCES inbox.cpp mission.cpp heading.cpp agent.cpp
  DEPS voroswarm::coverage
  TESTS test/agent_test.cpp test/inbox_test.cpp)
