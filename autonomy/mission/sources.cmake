# Mission plan: our YAML/JSON format (msh_config's reader, nlohmann-json) and QGroundControl
# .plan import.
find_package(nlohmann_json REQUIRED)
foreach(f local_tangent_plane.cpp mission_plan.cpp mission_parser.cpp)
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${f})
    list(APPEND MSH_AUTONOMY_SOURCES ${CMAKE_CURRENT_LIST_DIR}/${f})
  endif()
endforeach()
list(APPEND MSH_AUTONOMY_DEPS nlohmann_json::nlohmann_json)
