# msh_autonomy_testing: test doubles for the autonomy (the scripted FakeConnector). Test-only:
# never linked into msh or msh-voxl2.
msh_library(msh_autonomy_testing autonomy
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fake_connector.cpp ${CMAKE_CURRENT_SOURCE_DIR}/plans.cpp
  DEPS msh_autonomy)
