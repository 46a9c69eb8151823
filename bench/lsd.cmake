# LSD update from one ~3k-point depth frame (budget: <= 2 ms, DESIGN.md).
if(TARGET msh_autonomy)
  msh_bench(lsd_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/lsd_bench.cpp LIBS msh_autonomy)
endif()
