# msh_autonomy: the FSM-BT mission autonomy. Links nothing of the simulator (DESIGN.md); the
# same objects go into msh-voxl2.
# Root-level units (connector, params, blackboard, coordinator) and each sub-folder's
# sources.cmake, which appends to MSH_AUTONOMY_SOURCES / MSH_AUTONOMY_DEPS.
file(GLOB MSH_AUTONOMY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(sub bt fsm healthguard mission lsd nodes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/sources.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${sub}/sources.cmake)
  endif()
endforeach()
msh_library(msh_autonomy autonomy
  SOURCES ${MSH_AUTONOMY_SOURCES}
  DEPS msh_config Eigen3::Eigen ${MSH_AUTONOMY_DEPS})
# Test doubles (FakeConnector): msh_autonomy_testing, test-only.
msh_add_optional_subdirectory(testing)
