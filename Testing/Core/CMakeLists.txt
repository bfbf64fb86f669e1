# One folder per tier of Core, as there.
add_executable(LocalRemeshCoreTests
  Api/TestStages.cpp
  Base/TestThreadScratch.cpp
  Mesh/TestConformity.cpp
  Mesh/TestLockedSurface.cpp
  Mesh/TestTetMesh.cpp
  Mesh/TestTetScoreCache.cpp
  Motion/TestMotionReach.cpp
  Motion/TestNodeOrdering.cpp
  Motion/TestPseudoElastic.cpp
  Motion/TestRelaxation.cpp
  Quality/TestDegenerateClassification.cpp
  Quality/TestDistanceMeasures.cpp
  Quality/TestPredicates.cpp
  Quality/TestQualityObjective.cpp
  Quality/TestQualitySummary.cpp
  Quality/TestShapeMeasures.cpp
  Reconnect/TestEdgeRemoval.cpp
  Reconnect/TestFaceRemoval.cpp
  Reconnect/TestReconnection.cpp
  Reconnect/TestSweepMemory.cpp
  Remesh/TestLocalRemesh.cpp
  Remesh/TestMoveAndRemesh.cpp
  Repair/TestDegenerateRemoval.cpp
  Repair/TestNodePlacement.cpp
  Repair/TestUntangling.cpp)
target_include_directories(LocalRemeshCoreTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(LocalRemeshCoreTests PRIVATE LocalRemeshCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(LocalRemeshCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
