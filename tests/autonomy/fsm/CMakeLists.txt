msh_test(autonomy_fsm_test
  SOURCES transition_table_test.cpp fsm_test.cpp verifier_test.cpp verify_bt_test.cpp
  LIBS msh_autonomy yaml-cpp)  # fsm_test reads the shipped table with yaml-cpp, independently
