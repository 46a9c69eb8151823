msh_test(autonomy_fake_connector_test
  SOURCES fake_connector_test.cpp
  LIBS msh_autonomy_testing)
