msh_test(autonomy_fake_connector_test
  SOURCES fake_connector_test.cpp
  LIBS msh_autonomy_testing)
msh_test(autonomy_coordinator_test
  SOURCES coordinator_test.cpp
  LIBS msh_autonomy_testing)
msh_test(autonomy_navigation_frame_test
  SOURCES navigation_frame_test.cpp
  LIBS msh_autonomy_testing)
