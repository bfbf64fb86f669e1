# The VTK-free core. Built static with PIC and linked into the plugin, so the
# plugin is one self-contained LocalRemesh.so. One folder per tier, lowest
# first: Base, Quality, Mesh, then Motion and Reconnect, Repair, Size, Remesh;
# a file includes only its own folder and lower tiers (scripts/check-structure.py).
add_library(LocalRemeshCore STATIC
  Api/ArrayMesh.cpp
  Api/InputProblems.cpp
  Api/StageRecords.cpp
  Api/Stages.cpp
  Api/ThreadLoop.cpp
  Base/ThreadScratch.cpp
  Mesh/Conformity.cpp
  Mesh/EditStamps.cpp
  Mesh/LockedSurface.cpp
  Mesh/MeshInvariants.cpp
  Mesh/MeshLocks.cpp
  Mesh/MeshStatistics.cpp
  Mesh/PointSource.cpp
  Mesh/TetLocation.cpp
  Mesh/TetMesh.cpp
  Mesh/TetScoreCache.cpp
  Mesh/TrackedMesh.cpp
  Motion/AlgebraicMultigrid.cpp
  Motion/CompactStiffness.cpp
  Motion/ConjugateGradient.cpp
  Motion/MeshMotion.cpp
  Motion/MotionReach.cpp
  Motion/NodeGraph.cpp
  Motion/NodeOrdering.cpp
  Motion/PseudoElastic.cpp
  Motion/Relaxation.cpp
  Motion/RigidLayers.cpp
  Motion/StiffnessAssembly.cpp
  Quality/DegenerateClassification.cpp
  Quality/DistanceMeasures.cpp
  Quality/Predicates.cpp
  Quality/QualityObjective.cpp
  Quality/QualitySummary.cpp
  Quality/ShapeMeasures.cpp
  Quality/TetQuality.cpp
  Reconnect/EdgeRemoval.cpp
  Reconnect/FaceRemoval.cpp
  Reconnect/Reconnection.cpp
  Reconnect/SweepMemory.cpp
  Remesh/LocalRemesh.cpp
  Remesh/MoveAndRemesh.cpp
  Repair/BoundarySplit.cpp
  Repair/CavityStar.cpp
  Repair/DegenerateRemoval.cpp
  Repair/CavityMemory.cpp
  Repair/LastResorts.cpp
  Repair/RepairApply.cpp
  Repair/RepairCheck.cpp
  Repair/RepairComparison.cpp
  Repair/RepairPlan.cpp
  Repair/TypeRepairs.cpp
  Repair/LocalCopy.cpp
  Repair/NodePlacement.cpp
  Repair/StarKernel.cpp
  Repair/SurfaceBound.cpp
  Repair/Untangling.cpp
  Size/EdgeCollapse.cpp
  Size/EdgeSizing.cpp
  Size/EdgeSplit.cpp
  Size/SizeRule.cpp
  Size/TargetSize.cpp)
# Hidden symbols: inside LocalRemesh.so the core's calls are direct, not
# through the PLT (measured: reconnection 25% slower with default visibility).
set_target_properties(LocalRemeshCore PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(LocalRemeshCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(LocalRemeshCore PUBLIC _USE_MATH_DEFINES)
target_link_libraries(LocalRemeshCore
  PUBLIC OpenMeshCore
  PRIVATE CGAL::CGAL Eigen3::Eigen HYPRE::HYPRE)
target_compile_options(LocalRemeshCore PRIVATE -Wall -Wextra)

# ---------------------------------------------------------------------------
# The installed C++ library, for a solver's own process (no VTK, no ParaView):
# liblocalremesh.so is LocalRemeshCore linked whole. Its symbols stay hidden
# but those the API marks LOCALREMESH_API (Api/*.h); it carries CGAL and Eigen
# (compiled in) and links hypre, MPI and OpenMesh itself, and the API's
# headers include none of them, so a consumer needs no other package (checked
# by the test Api.cpp_loop_installed). Installed as the component
# LocalRemeshLibrary, alone (the plugin is not part of it):
#   cmake --install build --component LocalRemeshLibrary --prefix PREFIX
# gives PREFIX/lib/liblocalremesh.so, the core's headers in their tier folders
# under PREFIX/include/localremesh, and the CMake package in
# PREFIX/lib/cmake/LocalRemesh: find_package(LocalRemesh) and link
# LocalRemesh::Core (Examples/cpp_loop; docs/user-guide.md, "The C++ library").
# The plugin does not use it: it links LocalRemeshCore statically, as above.
# ---------------------------------------------------------------------------
set(LOCALREMESH_LIBRARY_COMPONENT LocalRemeshLibrary)
# (a shared library needs a source of its own; the code is the core's)
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshLibrary.cpp"
  CONTENT "// liblocalremesh.so: LocalRemeshCore linked whole (Core/CMakeLists.txt)\n")
add_library(LocalRemeshApi SHARED "${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshLibrary.cpp")
add_library(LocalRemesh::Core ALIAS LocalRemeshApi)
if (CMAKE_VERSION VERSION_LESS 3.24)
  target_link_libraries(LocalRemeshApi PRIVATE -Wl,--whole-archive LocalRemeshCore -Wl,--no-whole-archive)
else ()
  target_link_libraries(LocalRemeshApi PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,LocalRemeshCore>")
endif ()
# Only the API's names are exported: hidden visibility alone still leaves
# about 90 instantiations of std:: templates default (libstdc++ marks its
# namespace so). --no-undefined: every library it needs is linked to it.
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshLibrary.map" CONTENT [[
{
  global:
    extern "C++" {
      localremesh::api::*;
      typeinfo?for?localremesh::api::*;
      typeinfo?name?for?localremesh::api::*;
      vtable?for?localremesh::api::*;
    };
  local: *;
};
]] @ONLY)
target_link_options(LocalRemeshApi PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshLibrary.map" "LINKER:--no-undefined")
set_property(TARGET LocalRemeshApi APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshLibrary.map")
set_target_properties(LocalRemeshApi PROPERTIES
  OUTPUT_NAME localremesh
  EXPORT_NAME Core
  VERSION "${PROJECT_VERSION}"
  SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
# What the core's headers need of a consumer: their folder, C++17 and the
# core's PUBLIC definition.
target_include_directories(LocalRemeshApi INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/localremesh>")
target_compile_definitions(LocalRemeshApi INTERFACE _USE_MATH_DEFINES)
target_compile_features(LocalRemeshApi INTERFACE cxx_std_17)

install(TARGETS LocalRemeshApi EXPORT LocalRemeshTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT ${LOCALREMESH_LIBRARY_COMPONENT}
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT ${LOCALREMESH_LIBRARY_COMPONENT})
# Every header of the core, in its tier folder: the API's include the tiers
# below ("Remesh/LocalRemesh.h"). Only Mesh/LockedSurface.h includes OpenMesh,
# and the API's do not include it.
install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/"
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/localremesh"
  COMPONENT ${LOCALREMESH_LIBRARY_COMPONENT}
  FILES_MATCHING PATTERN "*.h")
include(CMakePackageConfigHelpers)
set(LOCALREMESH_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/LocalRemesh")
install(EXPORT LocalRemeshTargets NAMESPACE LocalRemesh::
  DESTINATION "${LOCALREMESH_PACKAGE_DIR}" COMPONENT ${LOCALREMESH_LIBRARY_COMPONENT})
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshConfig.cmake" CONTENT [[
# LocalRemesh's C++ library: the target LocalRemesh::Core (liblocalremesh.so,
# the headers of include/localremesh). It needs no other package.
include("${CMAKE_CURRENT_LIST_DIR}/LocalRemeshTargets.cmake")
]] @ONLY)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshConfig.cmake"
    "${CMAKE_CURRENT_BINARY_DIR}/LocalRemeshConfigVersion.cmake"
  DESTINATION "${LOCALREMESH_PACKAGE_DIR}" COMPONENT ${LOCALREMESH_LIBRARY_COMPONENT})
