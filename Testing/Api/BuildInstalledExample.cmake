# cmake -DBUILD_DIR=... -DCOMPONENT=... -DEXAMPLE_DIR=... -DWORK_DIR=... [-DLIBDIR=lib]
#   [-DINCLUDEDIR=include] [-DGENERATOR=...] [-DCXX_COMPILER=...] -P BuildInstalledExample.cmake
# Installs the component COMPONENT of the build BUILD_DIR into WORK_DIR/install,
# checks that it is the library alone, configures EXAMPLE_DIR against that
# prefix (CMAKE_PREFIX_PATH), builds it in WORK_DIR/build and runs it.
cmake_minimum_required(VERSION 3.16)
foreach (var BUILD_DIR COMPONENT EXAMPLE_DIR WORK_DIR)
  if (NOT DEFINED ${var})
    message(FATAL_ERROR "cpp_loop_installed: error: -D${var}=... not given")
  endif ()
endforeach ()
if (NOT LIBDIR)
  set(LIBDIR lib)
endif ()
if (NOT INCLUDEDIR)
  set(INCLUDEDIR include)
endif ()

function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "cpp_loop_installed: error: ${what} failed (${result})")
  endif ()
endfunction ()

set(prefix "${WORK_DIR}/install")
file(REMOVE_RECURSE "${WORK_DIR}")
run("the install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --component "${COMPONENT}")

# The library, the headers and the package; not the plugin.
file(GLOB_RECURSE installed RELATIVE "${prefix}" "${prefix}/*")
foreach (expected ${INCLUDEDIR}/localremesh/Api/Stages.h ${INCLUDEDIR}/localremesh/Remesh/LocalRemesh.h
    ${LIBDIR}/cmake/LocalRemesh/LocalRemeshConfig.cmake ${LIBDIR}/cmake/LocalRemesh/LocalRemeshConfigVersion.cmake
    ${LIBDIR}/cmake/LocalRemesh/LocalRemeshTargets.cmake ${LIBDIR}/liblocalremesh.so)
  if (NOT EXISTS "${prefix}/${expected}")
    message(FATAL_ERROR "cpp_loop_installed: error: ${expected} not installed")
  endif ()
endforeach ()
foreach (file IN LISTS installed)
  if (file MATCHES "paraview|plugin|\\.cpp$|^bin/")
    message(FATAL_ERROR "cpp_loop_installed: error: the component installed ${file}")
  endif ()
endforeach ()
list(LENGTH installed count)
message(STATUS "installed ${count} files into ${prefix}")
# A consumer needs no other package: the link interface names none, and the
# API's headers include none (the compiler's list of what Api/Stages.h includes).
file(READ "${prefix}/${LIBDIR}/cmake/LocalRemesh/LocalRemeshTargets.cmake" targets)
if (targets MATCHES "[A-Z_]*LINK_[A-Z_]*LIBRARIES[^\n]*")
  message(FATAL_ERROR "cpp_loop_installed: error: LocalRemesh::Core has a link interface: ${CMAKE_MATCH_0}")
endif ()
if (CXX_COMPILER)
  execute_process(COMMAND "${CXX_COMPILER}" -std=c++17 -M -x c++ "-I${prefix}/${INCLUDEDIR}/localremesh"
      "${prefix}/${INCLUDEDIR}/localremesh/Api/Stages.h"
    RESULT_VARIABLE result OUTPUT_VARIABLE included ERROR_VARIABLE included)
  if (NOT result EQUAL 0 OR included MATCHES "OpenMesh|CGAL|eigen3|hypre|boost|mpi")
    message(FATAL_ERROR "cpp_loop_installed: error: Api/Stages.h needs another package: ${included}")
  endif ()
  message(STATUS "Api/Stages.h includes the core's headers and the standard library's alone")
endif ()

set(configure "${CMAKE_COMMAND}" -S "${EXAMPLE_DIR}" -B "${WORK_DIR}/build"
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
  # only the prefix: no package registry
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if (GENERATOR)
  list(APPEND configure -G "${GENERATOR}")
endif ()
if (CXX_COMPILER)
  list(APPEND configure "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif ()
run("configuring the example" ${configure})
file(STRINGS "${WORK_DIR}/build/CMakeCache.txt" found REGEX "^LocalRemesh_DIR:")
if (NOT found STREQUAL "LocalRemesh_DIR:PATH=${prefix}/${LIBDIR}/cmake/LocalRemesh")
  message(FATAL_ERROR "cpp_loop_installed: error: the example found ${found}, not the prefix's package")
endif ()
message(STATUS "found LocalRemesh in the prefix: ${found}")
run("building the example" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("the example" "${WORK_DIR}/build/cpp_loop")
