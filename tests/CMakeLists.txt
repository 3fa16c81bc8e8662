find_package(GTest REQUIRED)
include(GoogleTest)
# Each test folder builds one executable; their tests are registered with ctest one by one.
foreach(dir motion files world x3d cli fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(STRIDE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# package.consumer: `cmake --install` into a temporary prefix, then a project of its own (tests/consumer) that
# finds the package, sets no C++ standard, links stride::motion, stride::world and stride::x3d, reads a world
# and walks it. (Not under STRIDE_FUZZ: libFuzzer's instrumentation would need the fuzzer's own link.)
if(TARGET stride_x3d AND TARGET stride_world AND NOT STRIDE_FUZZ)
  set(CONSUMER_LINK_FLAGS "")
  if(STRIDE_SANITIZE)
    set(CONSUMER_LINK_FLAGS "-fsanitize=address,undefined")
  endif()
  add_test(NAME package.consumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
    -DCXX=${CMAKE_CXX_COMPILER} -DLINK_FLAGS=${CONSUMER_LINK_FLAGS} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 600)
endif()
