# The VTK-free core. Built static with PIC and linked into the plugin, so the
# plugin is one self-contained LocalRemesh.so.
add_library(LocalRemeshCore STATIC
  DegenerateClassification.cpp
  DistanceMeasures.cpp
  EdgeRemoval.cpp
  FaceRemoval.cpp
  QualityObjective.cpp
  Reconnection.cpp
  LockedSurface.cpp
  MeshInvariants.cpp
  MeshLocks.cpp
  Predicates.cpp
  ShapeMeasures.cpp
  TetGeometry.cpp
  TetMesh.cpp
  TetQuality.cpp)
set_target_properties(LocalRemeshCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(LocalRemeshCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(LocalRemeshCore PUBLIC _USE_MATH_DEFINES)
target_link_libraries(LocalRemeshCore
  PUBLIC OpenMeshCore
  PRIVATE CGAL::CGAL)
target_compile_options(LocalRemeshCore PRIVATE -Wall -Wextra)
