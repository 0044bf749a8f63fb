voroswarm_module(parallel
  SOURCES thread_pool.cpp
  DEPS Threads::Threads
  TESTS test/thread_pool_test.cpp)
