voroswarm_module(vehicle
  SOURCES single_integrator.cpp so3.cpp rotor_allocation.cpp rigid_body.cpp geometric_controller.cpp
          reference_governor.cpp heading_controller.cpp ground_contact.cpp quadrotor.cpp
  DEPS voroswarm::geometry Eigen3::Eigen
  TESTS test/single_integrator_test.cpp test/lee_reproduction_test.cpp test/quadrotor_test.cpp)
