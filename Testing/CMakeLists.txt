find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Fuzz)
add_subdirectory(Api)  # the installed C++ library, built against as a solver's project does

# The repository's shape: Core's includes point down its tiers, and
# nothing refers outside the repository.
add_test(NAME Structure.TiersAndReferences
  COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/check-structure.py")
set_tests_properties(Structure.TiersAndReferences PROPERTIES PASS_REGULAR_EXPRESSION "structure: 0 violation")

# pvpython and GUI tests run the built plugin in the real ParaView.
set(LOCALREMESH_PLUGIN "$<TARGET_FILE:LocalRemesh>")
set(LOCALREMESH_TEST_ENV
  "LOCALREMESH_PLUGIN=$<TARGET_FILE:LocalRemesh>"
  "LOCALREMESH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "LOCALREMESH_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/output")
add_subdirectory(Python)
add_subdirectory(XML)

# The README's demo and the Fig. 1 example, end to end, as a person runs them.
# Each test that starts an X server asks for its own display number (-n):
# with -a alone, a test could pick the number of a server that is still
# shutting down after the previous test and fail to connect. -noreset: pvpython
# probes the display, disconnects, and connects again; a server resetting after
# its last client left refuses that second connection now and then.
find_program(XVFB_RUN xvfb-run REQUIRED)
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
add_test(NAME Examples.Demo
  COMMAND "${XVFB_RUN}" -a -n 91 -s "-screen 0 1280x1024x24 -noreset" "${PVPYTHON_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Examples/demo.py" --plugin "$<TARGET_FILE:LocalRemesh>"
    --output "${CMAKE_CURRENT_BINARY_DIR}/output/demo")
add_test(NAME Examples.Fig1
  COMMAND "${XVFB_RUN}" -a -n 92 -s "-screen 0 1280x1024x24 -noreset" "${PVPYTHON_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Examples/fig1_isosurfaces.py" --plugin "$<TARGET_FILE:LocalRemesh>"
    --resolution 24 --output "${CMAKE_CURRENT_BINARY_DIR}/output/fig1")
# The demo is the moving sphere (Fig. 11); its time series is the GUI test's input.
set_tests_properties(Examples.Demo PROPERTIES
  PASS_REGULAR_EXPRESSION "summary: every step valid \\(no inverted tet, no degenerate tet with an interior node\\): yes; node count within 10% of the start: yes.*invariants of every Local Remesh step: all kept.*wrote .*remesh\\.pvd.*fig11_c_local_remesh\\.png.*demo done"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat;ERROR"
  FIXTURES_SETUP sphere_demo
  TIMEOUT 300)
# The former demo: the bundled sheared cube through the stages one by one.
add_test(NAME Examples.StagesDemo
  COMMAND "${XVFB_RUN}" -a -n 98 -s "-screen 0 1280x1024x24 -noreset" "${PVPYTHON_EXECUTABLE}"
    "${PROJECT_SOURCE_DIR}/Examples/stages_demo.py" --plugin "$<TARGET_FILE:LocalRemesh>"
    --output "${CMAKE_CURRENT_BINARY_DIR}/output/stages_demo")
set_tests_properties(Examples.StagesDemo PROPERTIES
  PASS_REGULAR_EXPRESSION "invariants: all kept.*Remove Degenerate Tets.*invariants: all kept.*wrote .*quality_final\\.png"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat;ERROR"
  TIMEOUT 300)
set_tests_properties(Examples.Fig1 PROPERTIES
  PASS_REGULAR_EXPRESSION "fig1_isosurfaces.png"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat;ERROR"
  TIMEOUT 300)
# The paper's §3.2 experiments (Table 2, threshold optimisation, the claim), end to end.
add_test(NAME Examples.Table2
  COMMAND "${PVPYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/table2.py"
    --plugin "$<TARGET_FILE:LocalRemesh>" --step 0.05 --output "${CMAKE_CURRENT_BINARY_DIR}/output/table2")
set_tests_properties(Examples.Table2 PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| all \\| [0-9]+ \\|.*paper's thresholds.*\\| shear \\|.*claim met"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat;ERROR"
  TIMEOUT 300)
# The paper's membrane case (§3.1, Figs. 9 and 10) at a small size: it fails (exit code 1)
# when a prescribed node is off x + d, a tet changes channel, the membrane changes or Check
# Mesh Invariants fails; skipped (77) when the plugin has no Pseudo-Elastic Deform.
add_test(NAME Examples.Membrane
  COMMAND "${PVPYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/membrane.py"
    --plugin "$<TARGET_FILE:LocalRemesh>" --size 0.25 --fractions 0.5,1.0
    --output "${CMAKE_CURRENT_BINARY_DIR}/output/membrane")
set_tests_properties(Examples.Membrane PROPERTIES
  PASS_REGULAR_EXPRESSION "below EAS 0\\.1 / 0\\.2 / 0\\.3 / 0\\.4 before.*\\| stretch \\| [0-9]+ / [0-9]+ / [0-9]+ / [0-9]+ \\|.*\\| compress \\| [0-9]+ / [0-9]+ / [0-9]+ / [0-9]+ \\|.*wrote .*fig10\\.png.*membrane: all checks passed"
  FAIL_REGULAR_EXPRESSION "[Dd]eprecat;ERROR;PROBLEM"
  SKIP_RETURN_CODE 77
  SKIP_REGULAR_EXPRESSION "membrane: skipped"
  TIMEOUT 120)
