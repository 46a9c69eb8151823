# Autonomy: Land tree tick (+ heap allocations per tick), event -> completed transition,
# Coordinator + Healthguard step (LSD excluded). Budgets in DESIGN.md.
if(TARGET msh_autonomy_testing)
  msh_bench(autonomy_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/autonomy_bench.cpp
            LIBS msh_autonomy_testing)
  target_compile_options(autonomy_bench PRIVATE -Wno-mismatched-new-delete)
endif()
