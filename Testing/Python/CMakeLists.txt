find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)

foreach (name IN ITEMS compute_quality reconnect remove_degenerate parallel record_changes membrane local_remesh pseudo_elastic sphere_duct long_loop)
  add_test(NAME Python.${name}
    COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py" -v)
  # ParaView's harness counts a deprecation warning as a failure; so do we.
  set_tests_properties(Python.${name} PROPERTIES
    ENVIRONMENT "${LOCALREMESH_TEST_ENV}"
    FAIL_REGULAR_EXPRESSION "[Dd]eprecat"
    TIMEOUT 900)
endforeach ()

# The batch command build/bin/localremesh (scripts/), run as a user runs it.
add_test(NAME Python.cli COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py" -v)
set_tests_properties(Python.cli PROPERTIES
  ENVIRONMENT "${LOCALREMESH_TEST_ENV};LOCALREMESH_COMMAND=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/localremesh"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat" TIMEOUT 900)

# The Python package (python/), built into <build>/python: its pytest suite with the
# python3 the module is built for (no ParaView), and, in pvpython, its results against
# the filters' bit for bit. (The command's hand-over of ParaView's formats runs into
# bin/localremesh, the pvpython command: LOCALREMESH_TEST_PVPYTHON_COMMAND.)
set(LOCALREMESH_PACKAGE_PATH "${PROJECT_BINARY_DIR}/python")
add_test(NAME Python.package
  COMMAND "${Python3_EXECUTABLE}" -m pytest -p no:cacheprovider -v "${CMAKE_CURRENT_SOURCE_DIR}/package")
set_tests_properties(Python.package PROPERTIES
  ENVIRONMENT "${LOCALREMESH_TEST_ENV};PYTHONPATH=${LOCALREMESH_PACKAGE_PATH};PYTHONDONTWRITEBYTECODE=1;LOCALREMESH_TEST_PVPYTHON_COMMAND=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/localremesh"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat"
  TIMEOUT 900)
add_test(NAME Python.package_filters
  COMMAND "${PVPYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_package_filters.py" -v)
set_tests_properties(Python.package_filters PROPERTIES
  ENVIRONMENT "${LOCALREMESH_TEST_ENV};PYTHONPATH=${LOCALREMESH_PACKAGE_PATH}:${CMAKE_CURRENT_SOURCE_DIR}/package;PYTHONDONTWRITEBYTECODE=1"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat"
  TIMEOUT 900)

# `pip install .` as a user runs it, without ParaView: a fresh venv over the system's
# site-packages (numpy, meshio, pytest) in <build>/Testing/pip_venv, a plain `pip install
# <source>` with build isolation (scikit-build-core and pybind11 from PyPI: a clear failure
# when PyPI is unreachable; the core compiles in scikit-build-core's own temporary build
# directory, checked not to be this build's), the package's pytest suite on the installed
# package (no PYTHONPATH) and the console script's --help. Slow: the core compiles again.
add_test(NAME Python.pip_install
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_pip_install.py"
    --source "${PROJECT_SOURCE_DIR}" --venv "${PROJECT_BINARY_DIR}/Testing/pip_venv"
    --build-dir "${PROJECT_BINARY_DIR}")
set_tests_properties(Python.pip_install PROPERTIES
  ENVIRONMENT "${LOCALREMESH_TEST_ENV};PYTHONDONTWRITEBYTECODE=1"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat"
  PASS_REGULAR_EXPRESSION "pip_install: all passed"
  SKIP_REGULAR_EXPRESSION "pip_install: SKIPPED"
  LABELS slow
  TIMEOUT 2400)
