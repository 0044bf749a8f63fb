# The replay viewer (viewer/): bundled by esbuild from its npm packages when scripts/setup.sh has
# installed them, and embedded in the library; without them run.html cannot be written.
set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
set(viewer_bundle ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
if(EXISTS ${viewer_dir}/node_modules/.bin/esbuild AND EXISTS ${viewer_dir}/node_modules/three AND EXISTS ${viewer_dir}/node_modules/uplot)
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${viewer_dir}/src/*)
  set(viewer_out ${CMAKE_CURRENT_BINARY_DIR}/viewer)
  add_custom_command(
    OUTPUT ${viewer_bundle}
    COMMAND ${viewer_dir}/node_modules/.bin/esbuild ${viewer_dir}/src/main.js --bundle --minify --format=iife --target=es2020
            --log-level=warning --outfile=${viewer_out}/viewer.js
    COMMAND ${CMAKE_COMMAND} -DSCRIPT=${viewer_out}/viewer.js -DSTYLE=${viewer_out}/viewer.css -DOUT=${viewer_bundle}
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_viewer.cmake
    DEPENDS ${viewer_sources} ${viewer_dir}/package-lock.json ${PROJECT_SOURCE_DIR}/cmake/embed_viewer.cmake
    WORKING_DIRECTORY ${viewer_dir}
    COMMENT "Bundling the replay viewer (esbuild)")
else()
  message(STATUS "voroswarm: viewer/node_modules missing (scripts/setup.sh installs them): built without the replay viewer")
  add_custom_command(OUTPUT ${viewer_bundle}
                     COMMAND ${CMAKE_COMMAND} -DOUT=${viewer_bundle} -P ${PROJECT_SOURCE_DIR}/cmake/embed_viewer.cmake
                     DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_viewer.cmake)
endif()
# Literals longer than the standard's minimum limit are fine for GCC and Clang.
set_source_files_properties(${viewer_bundle} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)

voroswarm_module(report
  SOURCES metrics_csv.cpp svg.cpp plots.cpp flight_plot.cpp command_plot.cpp safety_plot.cpp perception_plot.cpp geojson_output.cpp mcap_writer.cpp mcap_output.cpp run_folder.cpp run_output.cpp
          replay.cpp run_replay.cpp ${viewer_bundle}
  DEPS voroswarm::sim nlohmann_json::nlohmann_json
  TESTS test/run_folder_test.cpp test/svg_test.cpp test/plots_test.cpp test/geojson_output_test.cpp test/replay_test.cpp)
target_compile_definitions(voroswarm_report PRIVATE VOROSWARM_VERSION="${PROJECT_VERSION}")
if(TARGET report_test)
  target_compile_definitions(report_test PRIVATE VOROSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
