file(GLOB X3D_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(X3D_TEST_SOURCES AND TARGET stride_x3d)
  add_executable(x3d_tests ${X3D_TEST_SOURCES})
  target_link_libraries(x3d_tests PRIVATE stride::x3d stride::world stride::motion LibXml2::LibXml2 GTest::gtest GTest::gtest_main stride_warnings)
  # Tests find the shared schemas and the repository through these.
  target_compile_definitions(x3d_tests PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STRIDE_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(x3d_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS x3d)
endif()

# The Web3D X3D quality rules (../shared/x3d-qa) over the scenes of every shipped world: one run of the rules
# (x3d_qa.run, a fixture: 1.5 minutes or more and up to 4 GiB), then the checks on its report. The checks are
# skipped (exit 77) when the rules cannot run here (no ../shared/x3d-qa, Java or Saxon-HE); tools/x3d-qa.sh.
if(TARGET stride)
  set(X3D_QA_DIR ${CMAKE_CURRENT_BINARY_DIR}/x3d-qa)
  add_test(NAME x3d_qa.run COMMAND bash ${PROJECT_SOURCE_DIR}/tools/x3d-qa.sh run ${X3D_QA_DIR} $<TARGET_FILE:stride>)
  set_tests_properties(x3d_qa.run PROPERTIES FIXTURES_SETUP x3d_qa TIMEOUT 1500 LABELS x3d)
  add_test(NAME x3d_qa.shipped_worlds_clean COMMAND bash ${PROJECT_SOURCE_DIR}/tools/x3d-qa.sh check-clean ${X3D_QA_DIR})
  add_test(NAME x3d_qa.catches_planted_errors COMMAND bash ${PROJECT_SOURCE_DIR}/tools/x3d-qa.sh check-planted ${X3D_QA_DIR})
  set_tests_properties(x3d_qa.shipped_worlds_clean x3d_qa.catches_planted_errors PROPERTIES
    FIXTURES_REQUIRED x3d_qa SKIP_RETURN_CODE 77 LABELS x3d)
endif()
