# msh_scenarios: scenario schema + loader, the Simulation assembly, SimConnector, injection,
# outcome classification, transition oracle, SITL endpoint.
file(GLOB MSH_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# spdlog: the scenario load logs what an imported DEM holds (extent, elevation, nodata).
find_package(spdlog REQUIRED)
set(MSH_SCENARIOS_DEPS msh_config msh_engine spdlog::spdlog)
foreach(lib msh_autonomy msh_terrain msh_vehicle msh_mavlink)
  if(TARGET ${lib})
    list(APPEND MSH_SCENARIOS_DEPS ${lib})
  endif()
endforeach()
msh_library(msh_scenarios scenarios
  SOURCES ${MSH_SCENARIOS_SOURCES}
  DEPS ${MSH_SCENARIOS_DEPS})
# The oracle's specification, embedded so a trial needs no file beside the binary.
set(_msh_expected_fsm ${CMAKE_CURRENT_SOURCE_DIR}/data/expected-fsm.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_msh_expected_fsm})
file(READ ${_msh_expected_fsm} MSH_EXPECTED_FSM_YAML)
configure_file(${CMAKE_SOURCE_DIR}/cmake/expected_fsm_yaml.hpp.in
               ${CMAKE_BINARY_DIR}/generated/msh/expected_fsm_yaml.hpp @ONLY)
