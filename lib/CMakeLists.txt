# stride::motion — the motion engine: terrain, body, leg IK, keyframes, swing curves, footstep planner.
# C++ standard library and GLM only; no file I/O.
# The footstep planner's sources live in src/planner/ (its internal header beside them).
file(GLOB MOTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/planner/*.cpp)
add_library(stride_motion ${MOTION_SOURCES})
add_library(stride::motion ALIAS stride_motion)
set_target_properties(stride_motion PROPERTIES EXPORT_NAME motion OUTPUT_NAME stride_motion)
target_include_directories(stride_motion PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# C++20 travels with the target, so a project that links it needs to set no standard (std::span in terrain.hpp).
target_compile_features(stride_motion PUBLIC cxx_std_20)
target_link_libraries(stride_motion PUBLIC glm::glm PRIVATE stride_warnings)
install(TARGETS stride_motion EXPORT strideTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
