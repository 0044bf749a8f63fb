// The C extension of the voroswarm package (python/voroswarm/__init__.py re-exports it).
#include "bindings/common.hpp"

PYBIND11_MODULE(_voroswarm, m) {
  m.doc() = "voroswarm: decentralized Voronoi coverage control for drone swarms (the C++ library's bindings)";
  using namespace voroswarm::python;
  bind_geometry(m);
  bind_geo(m);
  bind_density(m);
  bind_coverage(m);
  bind_sphere(m);
  bind_perception(m);
  bind_scenario(m);
  bind_simulation(m);
}
