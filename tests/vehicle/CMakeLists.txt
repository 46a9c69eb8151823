msh_test(vehicle_tests
  SOURCES vehicle_params_test.cpp flight_test.cpp
  LIBS msh_vehicle yaml-cpp)
