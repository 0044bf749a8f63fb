voroswarm_module(report
  SOURCES metrics_csv.cpp svg.cpp plots.cpp run_output.cpp
  DEPS voroswarm::sim nlohmann_json::nlohmann_json)
target_compile_definitions(voroswarm_report PRIVATE VOROSWARM_VERSION="${PROJECT_VERSION}")
