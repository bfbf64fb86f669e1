# The batch command for solver loops: <build>/bin/localremesh, a pvpython program made from
# localremesh.in with the pvpython found here (its #! line) and the built plugin's path.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
set(LOCALREMESH_PLUGIN "$<TARGET_FILE:LocalRemesh>")
configure_file(localremesh.in "${CMAKE_CURRENT_BINARY_DIR}/localremesh.configured" @ONLY)
file(GENERATE
  OUTPUT "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/localremesh"
  INPUT "${CMAKE_CURRENT_BINARY_DIR}/localremesh.configured"
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
