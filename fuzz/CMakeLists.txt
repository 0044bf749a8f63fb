# libFuzzer harnesses (clang only): each links the modules it exercises, built with the
# fuzz preset's -fsanitize=fuzzer-no-link,address,undefined, and adds libFuzzer's main.
# scripts/fuzz.sh runs them; fuzz/README.md says how to run them long.
foreach(harness scenario positions cells sim_tick)
  add_executable(fuzz_${harness} ${harness}_fuzz.cpp)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${harness} PRIVATE ${PROJECT_SOURCE_DIR})
  voroswarm_warnings(fuzz_${harness})
endforeach()
target_link_libraries(fuzz_scenario PRIVATE voroswarm::scenario)
target_link_libraries(fuzz_positions PRIVATE voroswarm::scenario)
target_link_libraries(fuzz_cells PRIVATE voroswarm::density voroswarm::geometry)
target_link_libraries(fuzz_sim_tick PRIVATE voroswarm::sim)
