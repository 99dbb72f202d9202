gazelab_test(test_servo_protocols hw)
gazelab_test(test_backends hw)
