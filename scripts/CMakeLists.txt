# The batch command for solver loops: <build>/bin/localremesh, a pvpython program made from
# localremesh.in with the pvpython found here (its #! line), the built plugin's path and the
# folder of the Python helper package whose subpackage localremesh_tools.command is the
# command itself (tools/ in the source tree: no PYTHONPATH needed to run it from the build).
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
set(LOCALREMESH_PLUGIN "$<TARGET_FILE:LocalRemesh>")
set(LOCALREMESH_TOOLS "${PROJECT_SOURCE_DIR}/tools")
configure_file(localremesh.in "${CMAKE_CURRENT_BINARY_DIR}/localremesh.configured" @ONLY)
file(GENERATE
  OUTPUT "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/localremesh"
  INPUT "${CMAKE_CURRENT_BINARY_DIR}/localremesh.configured"
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
# The same command under the name the Python package's command (python/localremesh/cli.py)
# looks for on PATH to hand ParaView's own formats (.pvtu, .pvd, .vtm, ...) over to: a link
# beside it, so that <build>/bin on PATH is enough.
file(MAKE_DIRECTORY "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
file(CREATE_LINK localremesh "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/localremesh-pvpython" SYMBOLIC)
