# stride::world — world files (worlds/*.xml, schema worlds/world.xsd): the reader, the writer, the built-in
# schema and the engine's rules applied to a file. Uses stride::motion and libxml2 (PRIVATE). The scene and its
# writers (stride::x3d) know nothing of it: a scene is made from a Terrain and a Motion.
file(GLOB WORLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(stride_world ${WORLD_SOURCES})
add_library(stride::world ALIAS stride_world)
set_target_properties(stride_world PROPERTIES EXPORT_NAME world OUTPUT_NAME stride_world)
target_include_directories(stride_world PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(stride_world PUBLIC cxx_std_20)
target_link_libraries(stride_world PUBLIC stride::motion PRIVATE stride::files LibXml2::LibXml2 stride_warnings)
install(TARGETS stride_world EXPORT strideTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
