file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(CLI_TEST_SOURCES AND TARGET stride)
  add_executable(cli_tests ${CLI_TEST_SOURCES})
  target_link_libraries(cli_tests PRIVATE stride::x3d stride::world stride::motion LibXml2::LibXml2 GTest::gtest GTest::gtest_main stride_warnings)
  target_compile_definitions(cli_tests PRIVATE STRIDE_BINARY="$<TARGET_FILE:stride>"
    STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STRIDE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  add_dependencies(cli_tests stride)
  gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
endif()
