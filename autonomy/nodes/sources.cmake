# autonomy/nodes: the mission's action/condition BT nodes (register_mission_nodes).
list(APPEND MSH_AUTONOMY_SOURCES
     ${CMAKE_CURRENT_LIST_DIR}/mission_context.cpp
     ${CMAKE_CURRENT_LIST_DIR}/flight_nodes.cpp
     ${CMAKE_CURRENT_LIST_DIR}/mission_task_nodes.cpp
     ${CMAKE_CURRENT_LIST_DIR}/landing_nodes.cpp
     ${CMAKE_CURRENT_LIST_DIR}/energy_nodes.cpp
     ${CMAKE_CURRENT_LIST_DIR}/register_mission_nodes.cpp)
