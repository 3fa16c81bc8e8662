# A project outside stride that uses the installed package, as a user's would: find_package(stride), the
# three libraries, and no C++ standard of its own (the exported targets carry cxx_std_20). Built and run by
# the ctest test package.consumer (tests/consumer/run.cmake) against `cmake --install` into a temporary prefix.
cmake_minimum_required(VERSION 3.25)
project(stride_consumer LANGUAGES CXX)
find_package(stride REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE stride::motion stride::world stride::x3d)
