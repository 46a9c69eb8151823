msh_test(config_tests SOURCES reader_test.cpp LIBS msh_config)
