voroswarm_module(report
  SOURCES metrics_csv.cpp svg.cpp plots.cpp flight_plot.cpp command_plot.cpp safety_plot.cpp perception_plot.cpp geojson_output.cpp mcap_writer.cpp mcap_output.cpp run_folder.cpp run_output.cpp
  DEPS voroswarm::sim nlohmann_json::nlohmann_json
  TESTS test/run_folder_test.cpp test/svg_test.cpp test/plots_test.cpp test/geojson_output_test.cpp)
target_compile_definitions(voroswarm_report PRIVATE VOROSWARM_VERSION="${PROJECT_VERSION}")
