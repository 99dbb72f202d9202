gazelab_test(test_servo_protocols hw)
gazelab_test(test_backends hw)
gazelab_test(test_hardware_loop hw)
gazelab_test(test_hw_cli hw)
