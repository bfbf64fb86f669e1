# The VTK-free core. Built static with PIC and linked into the plugin, so the
# plugin is one self-contained LocalRemesh.so.
add_library(LocalRemeshCore STATIC
  CavityStar.cpp
  DegenerateClassification.cpp
  DegenerateRemoval.cpp
  DegenerateRepair.cpp
  LocalCopy.cpp
  LocalRemesh.cpp
  DistanceMeasures.cpp
  EdgeRemoval.cpp
  FaceRemoval.cpp
  QualityObjective.cpp
  Reconnection.cpp
  SweepMemory.cpp
  LockedSurface.cpp
  MeshInvariants.cpp
  MeshLocks.cpp
  Motion/MeshMotion.cpp
  Motion/NodeGraph.cpp
  Motion/PseudoElastic.cpp
  Motion/RigidLayers.cpp
  NodePlacement.cpp
  PointSource.cpp
  Predicates.cpp
  ShapeMeasures.cpp
  Size/EdgeSizing.cpp
  Size/TargetSize.cpp
  TetMesh.cpp
  TetQuality.cpp
  TetScoreCache.cpp
  ThreadScratch.cpp)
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
  PRIVATE CGAL::CGAL Eigen3::Eigen)
target_compile_options(LocalRemeshCore PRIVATE -Wall -Wextra)
