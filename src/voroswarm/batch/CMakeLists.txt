voroswarm_module(batch
  SOURCES sweep.cpp sweep_report.cpp hemisphere_study.cpp
  DEPS voroswarm::report voroswarm::sim voroswarm::scenario yaml-cpp Threads::Threads
  TESTS test/sweep_test.cpp test/hemisphere_study_test.cpp)
