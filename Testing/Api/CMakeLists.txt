# The installed C++ library as a solver's project uses it: the component
# LocalRemeshLibrary installed alone into a prefix under the build folder,
# Examples/cpp_loop configured with find_package(LocalRemesh) against that
# prefix only, built and run (BuildInstalledExample.cmake). It needs
# liblocalremesh.so built (the default target builds it).
add_test(NAME Api.cpp_loop_installed
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    -DCOMPONENT=LocalRemeshLibrary  # (Core/CMakeLists.txt)
    "-DLIBDIR=${CMAKE_INSTALL_LIBDIR}" "-DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}"
    "-DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/Examples/cpp_loop"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cpp_loop_installed"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildInstalledExample.cmake")
set_tests_properties(Api.cpp_loop_installed PROPERTIES
  PASS_REGULAR_EXPRESSION "found LocalRemesh in the prefix.*step 20: .*cpp_loop: all checks passed"
  FAIL_REGULAR_EXPRESSION "FAILED;cpp_loop_installed: error"
  TIMEOUT 600)
