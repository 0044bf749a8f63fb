# The built-in `voroswarm run` scenario is the field-test example, compiled in.
set(default_run_yaml ${PROJECT_SOURCE_DIR}/examples/field_test/field_test.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${default_run_yaml})
file(READ ${default_run_yaml} VOROSWARM_DEFAULT_RUN_YAML)
configure_file(default_run_scenario.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_run_scenario.cpp @ONLY)

add_executable(voroswarm main.cpp commands.cpp eval_command.cpp run_command.cpp sweep_command.cpp keys_command.cpp hemisphere_command.cpp view_command.cpp agent_command.cpp launch_command.cpp px4_bridge_command.cpp network_options.cpp interrupt.cpp progress.cpp default_scenario.cpp
                         ${CMAKE_CURRENT_BINARY_DIR}/default_run_scenario.cpp)
target_link_libraries(voroswarm PRIVATE voroswarm::batch voroswarm::net CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(voroswarm PRIVATE ${PROJECT_SOURCE_DIR})
voroswarm_warnings(voroswarm)
