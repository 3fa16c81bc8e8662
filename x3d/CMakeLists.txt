# stride::x3d — the scene: H-Anim humanoid, timelines, X3D / VRML97 / HTML writers (world files: x3d/world/).
# Uses stride::motion and libxml2 (PRIVATE: nothing of libxml2 appears in the public headers).
file(GLOB X3D_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(X3D_SOURCES)
  add_library(stride_x3d ${X3D_SOURCES})
  add_library(stride::x3d ALIAS stride_x3d)
  set_target_properties(stride_x3d PROPERTIES EXPORT_NAME x3d OUTPUT_NAME stride_x3d)
  target_include_directories(stride_x3d PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(stride_x3d PUBLIC cxx_std_20)
  target_link_libraries(stride_x3d PUBLIC stride::motion PRIVATE stride::files LibXml2::LibXml2 stride_warnings)
  install(TARGETS stride_x3d EXPORT strideTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
