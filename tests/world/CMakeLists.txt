# world_tests: the world-file module (stride::world): reading, writing, the schema and the engine's rules.
file(GLOB WORLD_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(WORLD_TEST_SOURCES AND TARGET stride_world)
  add_executable(world_tests ${WORLD_TEST_SOURCES})
  target_link_libraries(world_tests PRIVATE stride::world stride::motion GTest::gtest GTest::gtest_main
    stride_warnings)
  target_compile_definitions(world_tests PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(world_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS world)
endif()
# world_schema_tool: rewrites the schema's settings types from the field tables (tools/embed-world-schema.sh).
if(TARGET stride_world)
  add_executable(world_schema_tool ${CMAKE_CURRENT_SOURCE_DIR}/tool/world_schema_tool.cpp)
  target_link_libraries(world_schema_tool PRIVATE stride::world stride_warnings)
endif()
