msh_test(scenarios_tests
  SOURCES transition_oracle_test.cpp expected_fsm_test.cpp scenario_spec_test.cpp
          sim_connector_test.cpp trial_builder_test.cpp plan_generator_test.cpp
  LIBS msh_scenarios yaml-cpp)  # expected_fsm_test reads the paper table with yaml-cpp

# Terrain-relative flight: whole trials over a generated slope (label integration) and the
# refusal of a plan that leaves the terrain, at load and through `msh run` (exit 2).
msh_test(terrain_flight_tests
  SOURCES terrain_flight_test.cpp
  LIBS msh_scenarios
  LABELS integration)
if(TARGET msh)
  add_test(NAME cli.run_plan_off_the_terrain_exits_2
    COMMAND bash -c "\"$@\" 2>&1; echo \"rc=$?\"" _ $<TARGET_FILE:msh> run
            ${CMAKE_CURRENT_SOURCE_DIR}/data/off-map.yaml)
  set_tests_properties(cli.run_plan_off_the_terrain_exits_2 PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "off-map.yaml:7:5: waypoints\\[2\\]: leg from 'east' to 'beyond' leaves the terrain by [0-9.]+ m.*rc=2")
endif()
