# The VTK-free core. Built static with PIC and linked into the plugin, so the
# plugin is one self-contained LocalRemesh.so. One folder per tier, lowest
# first: Base, Quality, Mesh, then Motion and Reconnect, Repair, Size, Remesh;
# a file includes only its own folder and lower tiers (scripts/check-structure.py).
add_library(LocalRemeshCore STATIC
  Base/ThreadScratch.cpp
  Mesh/Conformity.cpp
  Mesh/LockedSurface.cpp
  Mesh/MeshInvariants.cpp
  Mesh/MeshLocks.cpp
  Mesh/PointSource.cpp
  Mesh/TetLocation.cpp
  Mesh/TetMesh.cpp
  Mesh/TetScoreCache.cpp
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
  Repair/CavityStar.cpp
  Repair/DegenerateRemoval.cpp
  Repair/DegenerateRepair.cpp
  Repair/LocalCopy.cpp
  Repair/NodePlacement.cpp
  Repair/StarKernel.cpp
  Repair/Untangling.cpp
  Size/EdgeSizing.cpp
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
