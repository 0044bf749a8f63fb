find_package(benchmark REQUIRED)
find_package(CGAL REQUIRED)
add_executable(coverage_bench coverage_bench.cpp)
target_link_libraries(coverage_bench PRIVATE voroswarm::coverage benchmark::benchmark CGAL::CGAL)
voroswarm_warnings(coverage_bench)
# CGAL's headers do not build warning-free under -Wconversion -Wshadow.
target_compile_options(coverage_bench PRIVATE -Wno-conversion -Wno-shadow)

add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE voroswarm::report benchmark::benchmark)
voroswarm_warnings(sim_bench)

add_executable(mixture_bench mixture_bench.cpp)
target_link_libraries(mixture_bench PRIVATE voroswarm::coverage benchmark::benchmark)
voroswarm_warnings(mixture_bench)

add_executable(safety_bench safety_bench.cpp)
target_link_libraries(safety_bench PRIVATE voroswarm::agent benchmark::benchmark)
voroswarm_warnings(safety_bench)

add_executable(sphere_bench sphere_bench.cpp)
target_link_libraries(sphere_bench PRIVATE voroswarm::geometry benchmark::benchmark CGAL::CGAL)
voroswarm_warnings(sphere_bench)
target_compile_options(sphere_bench PRIVATE -Wno-conversion -Wno-shadow)  # CGAL's headers

add_executable(perception_bench perception_bench.cpp)
target_link_libraries(perception_bench PRIVATE voroswarm::perception benchmark::benchmark)
voroswarm_warnings(perception_bench)
