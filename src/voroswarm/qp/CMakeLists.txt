voroswarm_module(qp
  SOURCES dense_qp.cpp
  DEPS Eigen3::Eigen
  TESTS test/dense_qp_test.cpp)
