# Fuzz targets (tests/fuzz): the world reader and terrain + planning + synthesis.
#   STRIDE_FUZZ=ON (clang++): libFuzzer executables fuzz_world_reader and fuzz_plan, built with
#     -fsanitize=fuzzer,address,undefined (the libraries with fuzzer-no-link, see the top-level CMakeLists.txt).
#     tools/fuzz.sh builds and runs them.
#   Otherwise (any compiler, the normal and sanitizer builds): the same targets with a replay main()
#     (replay_main.cpp), registered with ctest to run every seed and every committed regression input once.
set(FUZZ_SEEDS_WORLD ${PROJECT_SOURCE_DIR}/worlds ${PROJECT_SOURCE_DIR}/tests/cli/hostile_inputs
  ${PROJECT_SOURCE_DIR}/tests/cli/bad_worlds ${CMAKE_CURRENT_SOURCE_DIR}/regressions/world_reader)
set(FUZZ_SEEDS_PLAN ${CMAKE_CURRENT_SOURCE_DIR}/seeds/plan ${CMAKE_CURRENT_SOURCE_DIR}/regressions/plan)

if(STRIDE_FUZZ)
  add_executable(fuzz_world_reader fuzz_world_reader.cpp)
  target_link_libraries(fuzz_world_reader PRIVATE stride::world stride::motion stride_warnings)
  target_link_options(fuzz_world_reader PRIVATE -fsanitize=fuzzer)
  add_executable(fuzz_plan fuzz_plan.cpp)
  target_link_libraries(fuzz_plan PRIVATE stride::motion stride_warnings)
  target_link_options(fuzz_plan PRIVATE -fsanitize=fuzzer)
else()
  if(TARGET stride_world)
    add_executable(fuzz_world_reader_replay fuzz_world_reader.cpp replay_main.cpp)
    target_link_libraries(fuzz_world_reader_replay PRIVATE stride::world stride::motion stride_warnings)
    add_test(NAME fuzz.world_reader.seeds_and_regressions COMMAND fuzz_world_reader_replay ${FUZZ_SEEDS_WORLD})
    set_tests_properties(fuzz.world_reader.seeds_and_regressions PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
  add_executable(fuzz_plan_replay fuzz_plan.cpp replay_main.cpp)
  target_link_libraries(fuzz_plan_replay PRIVATE stride::motion stride_warnings)
  add_test(NAME fuzz.plan.seeds_and_regressions COMMAND fuzz_plan_replay ${FUZZ_SEEDS_PLAN})
  set_tests_properties(fuzz.plan.seeds_and_regressions PROPERTIES LABELS fuzz TIMEOUT 300)
endif()
