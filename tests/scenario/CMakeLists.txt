function(gazelab_scenario_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gazelab_scenario GTest::gtest_main ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE GAZELAB_BINARY="$<TARGET_FILE:gazelab>"
                                             GAZELAB_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scenario)
endfunction()

include(GoogleTest)
gazelab_scenario_test(test_uc9_core_scenarios)
gazelab_scenario_test(test_uc9_tracking)
gazelab_scenario_test(test_replay)
