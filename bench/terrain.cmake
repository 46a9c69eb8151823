msh_bench(terrain_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/terrain_bench.cpp LIBS msh_terrain)
