msh_test(vehicle_tests
  SOURCES vehicle_params_test.cpp flight_test.cpp atmosphere_rotor_test.cpp battery_test.cpp fuel_gauge_test.cpp fault_table_test.cpp sensors_test.cpp estimator_test.cpp fc_test.cpp ode_terrain_test.cpp determinism_test.cpp
  LIBS msh_vehicle)
