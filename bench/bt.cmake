# Behavior tree engine: tick cost and allocations per tick of a ~25-node tree.
msh_bench(bt_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/bt_bench.cpp LIBS msh_autonomy)
target_compile_options(bt_bench PRIVATE -Wno-mismatched-new-delete)
