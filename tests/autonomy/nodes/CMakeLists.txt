msh_test(autonomy_nodes_test
  SOURCES mission_nodes_test.cpp terrain_hold_test.cpp prior_map_test.cpp
  LIBS msh_autonomy_testing)
