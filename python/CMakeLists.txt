# The Python package localremesh (pyproject.toml at the top; docs: python/README.md):
# the module localremesh._core, the core's API (Core/Api) for numpy, and
# the pure-Python package python/localremesh. In the normal build both land in
# <build>/python/localremesh (the .py files as symbolic links to the sources),
# so that PYTHONPATH=<build>/python imports it (the tests do); under
# scikit-build-core the module goes into the wheel's localremesh/ (the install
# component python, the only one the wheel takes).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
# Debian's pybind11-dev in the normal build, PyPI's pybind11 in pip's isolated one
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(LocalRemeshPython MODULE src/localremesh_bindings.cpp)
set_target_properties(LocalRemeshPython PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/localremesh")
target_link_libraries(LocalRemeshPython PRIVATE LocalRemeshCore)
# The core's symbols stay inside the module: under pvpython the plugin holds a copy of its own.
target_link_options(LocalRemeshPython PRIVATE "LINKER:--exclude-libs,ALL")
target_compile_options(LocalRemeshPython PRIVATE -Wall -Wextra)

if (SKBUILD)
  install(TARGETS LocalRemeshPython LIBRARY DESTINATION localremesh COMPONENT python)
else ()
  file(GLOB _localremesh_py CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/localremesh/*.py")
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/localremesh")
  foreach (_py IN LISTS _localremesh_py)
    get_filename_component(_name "${_py}" NAME)
    file(CREATE_LINK "${_py}" "${CMAKE_CURRENT_BINARY_DIR}/localremesh/${_name}" SYMBOLIC)
  endforeach ()
endif ()
