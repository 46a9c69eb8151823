# msh_terrain: DEM import, procedural terrain, hazard map, OctoMap, ODE geometry.
set(MSH_TERRAIN_SOURCES heightmap.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
endif()
msh_library(msh_terrain terrain
  SOURCES ${MSH_TERRAIN_SOURCES}
  DEPS msh_config msh_engine Eigen3::Eigen ${MSH_TERRAIN_DEPS}
  PRIVATE_DEPS ${MSH_TERRAIN_PRIVATE_DEPS})
