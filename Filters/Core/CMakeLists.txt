# The VTK-free core. Built static with PIC and linked into the plugin, so the
# plugin is one self-contained LocalRemesh.so.
add_library(LocalRemeshCore STATIC
  CavityStar.cpp
  DegenerateClassification.cpp
  DegenerateRemoval.cpp
  DegenerateRepair.cpp
  LocalCopy.cpp
  DistanceMeasures.cpp
  EdgeRemoval.cpp
  FaceRemoval.cpp
  QualityObjective.cpp
  Reconnection.cpp
  LockedSurface.cpp
  MeshInvariants.cpp
  MeshLocks.cpp
  NodePlacement.cpp
  PointSource.cpp
  Predicates.cpp
  ShapeMeasures.cpp
  TetGeometry.cpp
  TetMesh.cpp
  TetQuality.cpp)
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
  PRIVATE CGAL::CGAL)
target_compile_options(LocalRemeshCore PRIVATE -Wall -Wextra)
