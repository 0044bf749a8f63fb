voroswarm_module(density
  SOURCES density.cpp targets.cpp moments.cpp uniform_moments.cpp gaussian_moments.cpp
    monomial_moments.cpp taylor_moments.cpp sphere/spherical_density.cpp
  DEPS voroswarm::geometry Boost::boost
  TESTS test/density_test.cpp test/moments_test.cpp test/taylor_moments_test.cpp test/partition_property_test.cpp
        test/targets_test.cpp)
