# files_tests: stride::files, the bounded read and the atomic writer.
if(TARGET stride_files)
  add_executable(files_tests files_test.cpp)
  target_link_libraries(files_tests PRIVATE stride::files GTest::gtest GTest::gtest_main stride_warnings)
  gtest_discover_tests(files_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS files)
endif()
