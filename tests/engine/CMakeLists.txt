msh_test(engine_tests
  SOURCES sim_time_test.cpp rng_test.cpp scheduler_test.cpp trace_test.cpp
  LIBS msh_engine)
