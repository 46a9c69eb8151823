# autonomy/fsm: transition table (YAML, read with msh_config), states, FSM, verifier.
list(APPEND MSH_AUTONOMY_SOURCES
     ${CMAKE_CURRENT_LIST_DIR}/transition_table.cpp
     ${CMAKE_CURRENT_LIST_DIR}/state.cpp
     ${CMAKE_CURRENT_LIST_DIR}/fsm.cpp
     ${CMAKE_CURRENT_LIST_DIR}/event_queue.cpp
     ${CMAKE_CURRENT_LIST_DIR}/verifier.cpp
     ${CMAKE_CURRENT_LIST_DIR}/bt_state.cpp
     ${CMAKE_CURRENT_LIST_DIR}/bt_analyzer.cpp)
