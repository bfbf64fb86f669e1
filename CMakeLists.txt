cmake_minimum_required(VERSION 3.16)
project(LocalRemesh VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# ---- The Python package (python/, pyproject.toml) ---------------------------
# Under scikit-build-core (pip install .: SKBUILD) or with -DLOCALREMESH_PARAVIEW=OFF
# only the core and the module localremesh._core are built: no ParaView, no plugin,
# no tests. The normal build also builds the module, into <build>/python.
option(LOCALREMESH_PARAVIEW "Build the ParaView plugin and the tests (OFF: the core and the Python module only)" ON)
if (SKBUILD)
  set(LOCALREMESH_PARAVIEW OFF)
endif ()
if (LOCALREMESH_PARAVIEW)
  # ParaView first: it brings its own VTK 9.2 (never find_package(VTK) before it).
  find_package(ParaView 5.11 REQUIRED)
endif ()
# ---- (the package's other line: after add_subdirectory(Core)) ----
find_package(OpenMesh REQUIRED)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# hypre's BoomerAMG preconditions the elastic solve; Debian's libhypre-dev is
# built on MPI and ships no CMake package.
find_package(MPI REQUIRED COMPONENTS C CXX)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY HYPRE)
if (NOT HYPRE_INCLUDE_DIR OR NOT HYPRE_LIBRARY)
  message(FATAL_ERROR "hypre not found (Debian: libhypre-dev; scripts/install-deps.sh installs it)")
endif ()
add_library(HYPRE::HYPRE INTERFACE IMPORTED)
set_target_properties(HYPRE::HYPRE PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${HYPRE_LIBRARY};MPI::MPI_CXX")

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# A static plugin cannot be loaded by ParaView.
set(BUILD_SHARED_LIBS ON)

include(CTest)

# The algorithms: plain C++17, no VTK.
add_subdirectory(Core)
# ---- The Python package (the block above): the module; without ParaView, nothing else.
add_subdirectory(python)
if (NOT LOCALREMESH_PARAVIEW)
  return()
endif ()
# ----

set("_paraview_plugin_default_${CMAKE_PROJECT_NAME}" ON)
paraview_plugin_scan(
  PLUGIN_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  REQUIRES_MODULES required_modules)
paraview_plugin_build(
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS ${plugins})

add_subdirectory(scripts)  # bin/localremesh, the batch command
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
