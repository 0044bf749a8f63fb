cmake_minimum_required(VERSION 3.25)
project(voroswarm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VOROSWARM_WERROR "Treat compiler warnings as errors" OFF)
option(VOROSWARM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(VOROSWARM_BUILD_BENCH "Build the Google Benchmark binaries (needs CGAL)" OFF)

include(cmake/voroswarm_module.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

if(VOROSWARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Modules, bottom to top; each may use only those above it in this list (see docs/architecture.md).
add_subdirectory(src/voroswarm/geometry)
add_subdirectory(src/voroswarm/density)
add_subdirectory(src/voroswarm/coverage)
add_subdirectory(src/voroswarm/vehicle)
add_subdirectory(src/voroswarm/scenario)
add_subdirectory(src/voroswarm/sim)
add_subdirectory(src/voroswarm/report)
add_subdirectory(src/voroswarm/batch)
add_subdirectory(apps)

if(VOROSWARM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(VOROSWARM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
