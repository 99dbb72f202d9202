gazelab_test(test_servo_protocols hw)
gazelab_test(test_dynamixel hw)
gazelab_test(test_backends hw)
gazelab_test(test_hardware_loop hw)
gazelab_test(test_hw_cli hw)

# As gazelab_test, with the prefix visca. on every test: ctest's -R is case-sensitive and the suites are CamelCase,
# so that ctest -R visca runs them all.
add_executable(test_visca test_visca.cpp)
target_link_libraries(test_visca PRIVATE gazelab_scenario GTest::gtest_main)
target_include_directories(test_visca PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_options(test_visca PRIVATE ${GAZELAB_TEST_OPTIMIZE})
target_compile_definitions(test_visca PRIVATE GAZELAB_BINARY="$<TARGET_FILE:gazelab>"
                                              GAZELAB_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
gtest_discover_tests(test_visca DISCOVERY_TIMEOUT 60 TEST_PREFIX visca. PROPERTIES LABELS hw)
gazelab_test(test_line_faults hw)
