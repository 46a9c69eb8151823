# msh_scenarios: scenario schema + loader, the Simulation assembly, SimConnector, injection,
# outcome classification, transition oracle, SITL endpoint.
find_package(yaml-cpp REQUIRED)
file(GLOB MSH_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(MSH_SCENARIOS_DEPS msh_engine yaml-cpp)
foreach(lib msh_autonomy msh_terrain msh_vehicle msh_mavlink)
  if(TARGET ${lib})
    list(APPEND MSH_SCENARIOS_DEPS ${lib})
  endif()
endforeach()
msh_library(msh_scenarios scenarios
  SOURCES ${MSH_SCENARIOS_SOURCES}
  DEPS ${MSH_SCENARIOS_DEPS})
