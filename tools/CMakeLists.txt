# The stride command: one source file per subcommand in tools/src/, CLI11 for the options.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(CLI_SOURCES AND TARGET stride_x3d AND TARGET stride_world)
  find_package(CLI11 REQUIRED)
  add_executable(stride ${CLI_SOURCES})
  target_compile_definitions(stride PRIVATE STRIDE_VERSION="${PROJECT_VERSION}")
  target_link_libraries(stride PRIVATE stride::x3d stride::world stride::files stride::motion CLI11::CLI11 stride_warnings)
  install(TARGETS stride)
endif()
