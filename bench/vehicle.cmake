# Vehicle: physics + flight-controller step, LRF sample, 64x48 depth frame.
if(TARGET msh_vehicle)
  msh_bench(vehicle_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/vehicle_bench.cpp
            LIBS msh_vehicle msh_terrain)
endif()
