add_executable(LocalRemeshFilterTests TestComputeEENEQuality.cxx TestLocalRemeshConversion.cxx
  TestReconnectDPFlips.cxx TestRemoveDegenerateTets.cxx
  TestPseudoElasticDeform.cxx TestLocalRemesh.cxx TestPropertyDefaults.cxx TestBadInput.cxx)
target_link_libraries(LocalRemeshFilterTests PRIVATE LocalRemesh::Filters GTest::gtest GTest::gtest_main)
gtest_discover_tests(LocalRemeshFilterTests TEST_PREFIX "Cxx." DISCOVERY_TIMEOUT 60)
# the conversion header is private to the module and includes the core
target_include_directories(LocalRemeshFilterTests PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_link_libraries(LocalRemeshFilterTests PRIVATE LocalRemeshCore)
# TestPropertyDefaults reads the server-manager XML files
target_link_libraries(LocalRemeshFilterTests PRIVATE VTK::IOXMLParser)
target_compile_definitions(LocalRemeshFilterTests PRIVATE
  LOCALREMESH_PLUGIN_XML_DIR="${PROJECT_BINARY_DIR}/Plugin"
  LOCALREMESH_USER_GUIDE="${PROJECT_SOURCE_DIR}/docs/user-guide.md")
