msh_test(scenarios_tests
  SOURCES transition_oracle_test.cpp expected_fsm_test.cpp scenario_spec_test.cpp
          sim_connector_test.cpp trial_builder_test.cpp plan_generator_test.cpp
  LIBS msh_scenarios yaml-cpp)  # expected_fsm_test reads the paper table with yaml-cpp
