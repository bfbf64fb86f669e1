add_executable(LocalRemeshCoreTests
  TestDegenerateClassification.cpp
  TestDegenerateRemoval.cpp
  TestDistanceMeasures.cpp
  TestEdgeRemoval.cpp
  TestFaceRemoval.cpp
  TestReconnection.cpp
  TestLocalRemesh.cpp
  TestLockedSurface.cpp
  TestNodePlacement.cpp
  TestPredicates.cpp
  TestPseudoElastic.cpp
  TestQualityObjective.cpp
  TestShapeMeasures.cpp
  TestSweepMemory.cpp
  TestTetMesh.cpp
  TestTetScoreCache.cpp
  TestThreadScratch.cpp)
target_link_libraries(LocalRemeshCoreTests PRIVATE LocalRemeshCore GTest::gtest GTest::gtest_main)
gtest_discover_tests(LocalRemeshCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
