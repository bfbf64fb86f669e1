# GUI tests: the real ParaView client under Xvfb replays recorded Qt events
# and compares the render view with a baseline image.
find_program(PARAVIEW_EXECUTABLE paraview REQUIRED)
find_program(XVFB_RUN xvfb-run REQUIRED)
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)

set(gui_output "${CMAKE_CURRENT_BINARY_DIR}/output")
set(GUI_MESH "${gui_output}/compressed_cube.vtu")

add_test(NAME XML.MakeMesh
  COMMAND "${PVPYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/meshes.py"
    --size 0.1 --deform compress -o "${GUI_MESH}")
set_tests_properties(XML.MakeMesh PROPERTIES FIXTURES_SETUP gui_mesh)

set(display 93)
foreach (name IN ITEMS ComputeEENEQuality ReconnectDPFlips RemoveDegenerateTets)
  configure_file("${name}.xml.in" "${CMAKE_CURRENT_BINARY_DIR}/${name}.xml" @ONLY)
  add_test(NAME XML.${name}
    COMMAND "${XVFB_RUN}" -a -n ${display} -s "-screen 0 1280x1024x24 -noreset"
      "${PARAVIEW_EXECUTABLE}" --dr
      "--plugin-search-paths=$<TARGET_FILE_DIR:LocalRemesh>" --plugins=LocalRemesh
      "--test-script=${CMAKE_CURRENT_BINARY_DIR}/${name}.xml"
      "--test-directory=${gui_output}"
      "--test-baseline=${CMAKE_CURRENT_SOURCE_DIR}/Baseline/${name}.png"
      --exit)
  set_tests_properties(XML.${name} PROPERTIES
    FIXTURES_REQUIRED gui_mesh
    TIMEOUT 300)
  math(EXPR display "${display} + 1")
endforeach ()

# The demo's time series (Examples.Demo writes it) opened in the GUI, coloured by type.
# It shows Local Remesh's output: when that changes on purpose, run this test and copy
# ${gui_output}/SphereDuctSeries.png (the image it made) to Baseline/.
file(MAKE_DIRECTORY "${gui_output}")
set(SERIES "${CMAKE_CURRENT_BINARY_DIR}/../output/demo/remesh.pvd")
configure_file(SphereDuctSeries.xml.in "${CMAKE_CURRENT_BINARY_DIR}/SphereDuctSeries.xml" @ONLY)
add_test(NAME XML.SphereDuctSeries
  COMMAND "${XVFB_RUN}" -a -n 99 -s "-screen 0 1280x1024x24 -noreset"
    "${PARAVIEW_EXECUTABLE}" --dr
    "--plugin-search-paths=$<TARGET_FILE_DIR:LocalRemesh>" --plugins=LocalRemesh
    "--test-script=${CMAKE_CURRENT_BINARY_DIR}/SphereDuctSeries.xml"
    "--test-directory=${gui_output}"
    "--test-baseline=${CMAKE_CURRENT_SOURCE_DIR}/Baseline/SphereDuctSeries.png"
    --exit)
set_tests_properties(XML.SphereDuctSeries PROPERTIES FIXTURES_REQUIRED sphere_demo TIMEOUT 300)
