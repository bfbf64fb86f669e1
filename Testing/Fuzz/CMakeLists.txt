# The fuzz cases: a seeded randomized test in the normal suite, and with
# clang (LOCALREMESH_FUZZ=ON, see scripts/sanitize.sh) the libFuzzer target.
add_library(LocalRemeshStageCase STATIC StageCase.cpp)
target_include_directories(LocalRemeshStageCase PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  "${PROJECT_SOURCE_DIR}/Testing/Core")
target_link_libraries(LocalRemeshStageCase PUBLIC LocalRemeshCore)

add_executable(LocalRemeshFuzzCases TestStageCases.cpp)
target_link_libraries(LocalRemeshFuzzCases PRIVATE LocalRemeshStageCase GTest::gtest GTest::gtest_main)
target_compile_definitions(LocalRemeshFuzzCases PRIVATE
  LOCALREMESH_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
gtest_discover_tests(LocalRemeshFuzzCases TEST_PREFIX "Fuzz." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

option(LOCALREMESH_FUZZ "Build the libFuzzer target (clang)" OFF)
if(LOCALREMESH_FUZZ)
  add_executable(FuzzStages FuzzStages.cpp)
  target_link_libraries(FuzzStages PRIVATE LocalRemeshStageCase)
  target_link_options(FuzzStages PRIVATE -fsanitize=fuzzer)
  target_compile_options(FuzzStages PRIVATE -fsanitize=fuzzer)
endif()
