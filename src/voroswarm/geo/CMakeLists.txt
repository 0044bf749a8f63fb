list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

voroswarm_module(geo
  SOURCES local_frame.cpp geojson.cpp
  DEPS voroswarm::geometry nlohmann_json::nlohmann_json ${GeographicLib_LIBRARIES}
  TESTS test/geo_test.cpp)
