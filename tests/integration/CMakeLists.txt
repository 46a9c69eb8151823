if(NOT TARGET msh_scenarios)
  return()
endif()
# Whole trials: slower than unit tests (seconds each), label integration.
msh_test(trial_tests
  SOURCES trial_test.cpp
  LIBS msh_scenarios msh_montecarlo
  LABELS integration)

# SITL endpoint vs the hardware Connector (tests/integration/sitl, owned by the SITL work).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sitl/CMakeLists.txt)
  add_subdirectory(sitl)
endif()
