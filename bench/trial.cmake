if(TARGET msh_scenarios)
  msh_bench(trial_bench SOURCES trial_bench.cpp LIBS msh_scenarios)
endif()
