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
