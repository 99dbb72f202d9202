gazelab_test(test_servo_protocols hw)
gazelab_test(test_dynamixel hw)
gazelab_test(test_backends hw)
gazelab_test(test_hardware_loop hw)
gazelab_test(test_hw_cli hw)

# As gazelab_test, with the prefix visca. on every test: ctest's -R is case-sensitive and the suites are CamelCase,
# so that ctest -R visca runs them all.
add_executable(test_visca test_visca.cpp)
gazelab_test_target(test_visca)
gtest_discover_tests(test_visca DISCOVERY_TIMEOUT 60 TEST_PREFIX visca. PROPERTIES LABELS hw)
gazelab_test(test_line_faults hw)
