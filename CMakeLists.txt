cmake_minimum_required(VERSION 3.25)
project(stride VERSION 0.1.0 LANGUAGES CXX)

# stride: plans and synthesises humanoid walking over uneven terrain and writes it as X3D / VRML97.
# One target per top-level folder (and the world-file module in x3d/world); dependencies point one way:
# tools -> x3d, world -> motion (the scene knows nothing of world files).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(STRIDE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(STRIDE_BUILD_TESTS "Build the test executables" ON)
option(STRIDE_BUILD_BENCH "Build the Google Benchmark executables" ON)
option(STRIDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STRIDE_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Warnings for our own targets only (never for the dependencies' headers).
add_library(stride_warnings INTERFACE)
target_compile_options(stride_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(STRIDE_WERROR)
  target_compile_options(stride_warnings INTERFACE -Werror)
  # GCC 12 at -O3 reports a false -Wrestrict inside libstdc++'s std::string (GCC bug 105329); keep it a
  # warning so a Release build with warnings as errors still builds.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(stride_warnings INTERFACE -Wno-error=restrict)
  endif()
endif()
if(STRIDE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer (tests/fuzz, tools/fuzz.sh): every target gets coverage instrumentation and ASan + UBSan; only the
# fuzz executables link libFuzzer's main (-fsanitize=fuzzer, in tests/fuzz/CMakeLists.txt).
if(STRIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRIDE_FUZZ needs clang++ (cmake -DCMAKE_CXX_COMPILER=clang++ -DSTRIDE_FUZZ=ON)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(glm REQUIRED)
find_package(LibXml2 REQUIRED)

add_subdirectory(lib)
add_subdirectory(x3d/files)
add_subdirectory(x3d)
add_subdirectory(x3d/world)
add_subdirectory(tools)

if(STRIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Install and export so that another CMake project can find_package(stride).
include(CMakePackageConfigHelpers)
install(TARGETS stride_warnings EXPORT strideTargets)
install(EXPORT strideTargets NAMESPACE stride:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
configure_package_config_file(cmake/strideConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/strideConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/strideConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/strideConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/strideConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/stride)
