add_executable(LocalRemeshFilterTests TestComputeEENEQuality.cxx)
target_link_libraries(LocalRemeshFilterTests PRIVATE LocalRemesh::Filters GTest::gtest GTest::gtest_main)
gtest_discover_tests(LocalRemeshFilterTests TEST_PREFIX "Cxx." DISCOVERY_TIMEOUT 60)
