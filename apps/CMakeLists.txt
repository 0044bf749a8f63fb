add_executable(voroswarm main.cpp eval_command.cpp default_scenario.cpp)
target_link_libraries(voroswarm PRIVATE voroswarm::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(voroswarm PRIVATE ${PROJECT_SOURCE_DIR})
voroswarm_warnings(voroswarm)
