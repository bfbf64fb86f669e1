# A solver's loop on LocalRemesh's installed C++ library. Build it against an
# install prefix (docs/user-guide.md, "The C++ library"):
#   cmake -S Examples/cpp_loop -B build-loop -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-loop && build-loop/cpp_loop
cmake_minimum_required(VERSION 3.16)
project(cpp_loop LANGUAGES CXX)

find_package(LocalRemesh REQUIRED)

add_executable(cpp_loop main.cpp)
target_link_libraries(cpp_loop PRIVATE LocalRemesh::Core)
