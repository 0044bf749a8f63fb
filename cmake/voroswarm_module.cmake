# Shared compile settings for every voroswarm target.
function(voroswarm_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(VOROSWARM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# voroswarm_module(NAME SOURCES... DEPS ...): library voroswarm_<NAME>, alias voroswarm::<NAME>.
function(voroswarm_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;TESTS;TEST_DEPS" ${ARGN})
  add_library(voroswarm_${name} ${ARG_SOURCES})
  add_library(voroswarm::${name} ALIAS voroswarm_${name})
  target_include_directories(voroswarm_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(voroswarm_${name} PUBLIC ${ARG_DEPS})
  voroswarm_warnings(voroswarm_${name})
  if(VOROSWARM_BUILD_TESTS AND ARG_TESTS)
    add_executable(${name}_test ${ARG_TESTS})
    target_link_libraries(${name}_test PRIVATE voroswarm_${name} ${ARG_TEST_DEPS} GTest::gtest_main)
    voroswarm_warnings(${name}_test)
    gtest_discover_tests(${name}_test DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
