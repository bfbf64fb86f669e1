find_package(GTest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(Core)

# pvpython and GUI tests run the built plugin in the real ParaView.
set(LOCALREMESH_PLUGIN "$<TARGET_FILE:LocalRemesh>")
set(LOCALREMESH_TEST_ENV
  "LOCALREMESH_PLUGIN=$<TARGET_FILE:LocalRemesh>"
  "LOCALREMESH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "LOCALREMESH_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/output")
add_subdirectory(Python)
add_subdirectory(XML)
