file(GLOB X3D_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(X3D_TEST_SOURCES AND TARGET stride_x3d)
  add_executable(x3d_tests ${X3D_TEST_SOURCES})
  target_link_libraries(x3d_tests PRIVATE stride::x3d stride::world stride::motion LibXml2::LibXml2 GTest::gtest GTest::gtest_main stride_warnings)
  # Tests find the shared schemas and the repository through these.
  target_compile_definitions(x3d_tests PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STRIDE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(x3d_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS x3d)
endif()
