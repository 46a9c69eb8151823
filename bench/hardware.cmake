# MAVLink codec and PX4 Connector paths (hardware/).
if(TARGET msh_mavlink)
  msh_bench(mavlink_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/mavlink_bench.cpp LIBS msh_mavlink)
endif()
