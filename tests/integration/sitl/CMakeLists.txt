# `msh sitl`'s endpoint against the companion's PX4 Connector over loopback UDP, in lockstep.
if(NOT TARGET msh_scenarios OR NOT TARGET msh_hardware OR NOT TARGET msh_mavlink)
  return()
endif()
msh_test(sitl_tests
  SOURCES sitl_test.cpp
  LIBS msh_scenarios msh_hardware
  LABELS integration)

# Item 6's harness: `msh sitl` + the native msh-voxl2 as separate processes over loopback, in
# real time (about 5 minutes: the site search flies without depth frames, see docs/sitl.md), so
# label `hil` only (opt in: ctest -L hil). The check is the simulator's ground-truth verdict.
if(TARGET msh AND TARGET msh-voxl2)
  set(_hil_params
    --set healthguard.battery.voltage.trip=38.4 --set healthguard.battery.voltage.clear=39.6
    --set healthguard.battery.current.trip=160 --set healthguard.battery.current.clear=140
    --set healthguard.actuator.time_constant=0.1)
  add_test(NAME hil.arroyo_native
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_hil.sh --msh $<TARGET_FILE:msh>
            --scenario ${CMAKE_SOURCE_DIR}/scenarios/data/arroyo.yaml --duration 290
            --expect landed_safe --out ${CMAKE_CURRENT_BINARY_DIR}/hil_arroyo_native
            -- $<TARGET_FILE:msh-voxl2> --config ${CMAKE_SOURCE_DIR}/autonomy/data/autonomy.yaml
            --mission ${CMAKE_SOURCE_DIR}/scenarios/data/plans/arroyo.yaml
            --link udpout:127.0.0.1:{PORT} --max-time 250 ${_hil_params})
  set_tests_properties(hil.arroyo_native PROPERTIES LABELS hil TIMEOUT 420)
endif()
