# The Python module voroswarm: the C extension _voroswarm (pybind11) and the pure-Python package
# around it, laid out in the build tree as an importable package:
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import voroswarm"
# Debian's interpreter, /usr/bin/python3, is the one with Debian's NumPy, matplotlib and pytest.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${VOROSWARM_PYTHON})
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/voroswarm)
pybind11_add_module(_voroswarm
  bindings/module.cpp bindings/geometry.cpp bindings/geo.cpp bindings/density.cpp bindings/coverage.cpp bindings/sphere.cpp bindings/perception.cpp bindings/scenario.cpp
  bindings/simulation.cpp)
target_link_libraries(_voroswarm PRIVATE voroswarm::report)
target_include_directories(_voroswarm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
voroswarm_warnings(_voroswarm)
set_target_properties(_voroswarm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The package's Python files beside the extension, copied at every build.
file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voroswarm/*.py ${CMAKE_CURRENT_SOURCE_DIR}/voroswarm/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/voroswarm/py.typed)
add_custom_target(voroswarm_python_package ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${package_dir}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${package_sources} ${package_dir}
  DEPENDS ${package_sources}
  COMMENT "Python package voroswarm in ${package_dir}")
add_dependencies(_voroswarm voroswarm_python_package)

if(VOROSWARM_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${VOROSWARM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};VOROSWARM_SOURCE_DIR=${PROJECT_SOURCE_DIR};VOROSWARM_EXAMPLES_DIR=${PROJECT_BINARY_DIR}/examples;VOROSWARM_BIN=$<TARGET_FILE:voroswarm>;MPLBACKEND=Agg"
    TIMEOUT 600)
endif()
