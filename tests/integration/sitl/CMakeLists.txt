# `msh sitl`'s endpoint against the companion's PX4 Connector over loopback UDP, in lockstep.
if(NOT TARGET msh_scenarios OR NOT TARGET msh_hardware OR NOT TARGET msh_mavlink)
  return()
endif()
msh_test(sitl_tests
  SOURCES sitl_test.cpp
  LIBS msh_scenarios msh_hardware
  LABELS integration)
