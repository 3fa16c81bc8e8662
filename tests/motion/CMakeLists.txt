file(GLOB MOTION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(motion_tests ${MOTION_TEST_SOURCES})
target_link_libraries(motion_tests PRIVATE stride::motion GTest::gtest GTest::gtest_main stride_warnings)
gtest_discover_tests(motion_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS motion)
