# Cross-module tests.
add_executable(architecture_test architecture_test.cpp)
target_link_libraries(architecture_test PRIVATE GTest::gtest_main)
target_compile_definitions(architecture_test PRIVATE VOROSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
voroswarm_warnings(architecture_test)
gtest_discover_tests(architecture_test DISCOVERY_TIMEOUT 60)

# The spherical team cells and the sweep's cells over seeded random and degenerate site sets (the
# full runs: sphere_robustness --inputs 100000 [--construction sweep]).
add_executable(sphere_robustness sphere_robustness.cpp)
target_link_libraries(sphere_robustness PRIVATE voroswarm::geometry)
voroswarm_warnings(sphere_robustness)
add_test(NAME SphereCells.SeededRobustnessRun COMMAND sphere_robustness --inputs 2000)
add_test(NAME SphereSweep.SeededRobustnessRun COMMAND sphere_robustness --inputs 2000 --construction sweep)

# The example scenarios' outputs, byte for byte against recorded hashes.
add_test(NAME ExampleOutputs.SameBytesAsRecorded
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/example_outputs_test.sh $<TARGET_FILE:voroswarm>)

# run.mcap read back by an independent reader (npm @mcap/core).
add_test(NAME Mcap.ReadBackByTheMcapReader COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mcap_test.sh $<TARGET_FILE:voroswarm>)

# The replay page (run --html, hemisphere --html) in headless Chromium.
add_test(NAME Viewer.ReplayInHeadlessChromium COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh $<TARGET_FILE:voroswarm>)

# The distributed runtime: agent processes over DDS against the simulator, an agent killed and
# restarted, a launch interrupted.
add_test(NAME Runtime.AgentProcessesOverDds COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runtime_test.sh $<TARGET_FILE:voroswarm>)

# DDS Security: the keystore, a secure run equal to the simulator, intruders refused, messages
# tampered with in flight (by a preloaded man in the middle) rejected.
add_library(tamper_shim MODULE tamper_shim.c)
target_link_libraries(tamper_shim PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME Runtime.DdsSecurityRefusesIntruders
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh $<TARGET_FILE:voroswarm> $<TARGET_FILE:tamper_shim>)
