find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(stride_bench ${BENCH_SOURCES})
target_link_libraries(stride_bench PRIVATE stride::motion benchmark::benchmark benchmark::benchmark_main)
