if(NOT TARGET msh_scenarios)
  return()
endif()
# Whole trials: slower than unit tests (seconds each), label integration.
msh_test(trial_tests
  SOURCES trial_test.cpp
  LIBS msh_scenarios msh_montecarlo
  LABELS integration)

# SITL endpoint vs the hardware Connector (tests/integration/sitl, owned by the SITL work).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sitl/CMakeLists.txt)
  add_subdirectory(sitl)
endif()

# `msh run` / `msh replay --out`: a directory that cannot be made is refused before the trial
# runs (exit 2, the option and the reason); a good one gets the trace, series and events.
if(TARGET msh)
  foreach(_cmd run replay)
    add_test(NAME cli.${_cmd}_out_unwritable
      COMMAND bash -c "\"$@\" 2>&1; echo \"rc=$?\"" _ $<TARGET_FILE:msh> ${_cmd}
              ${CMAKE_SOURCE_DIR}/scenarios/data/arroyo.yaml --out /proc/msh_no_such_dir)
    set_tests_properties(cli.${_cmd}_out_unwritable PROPERTIES LABELS unit
      PASS_REGULAR_EXPRESSION "--out '/proc/msh_no_such_dir': cannot create the directory.*rc=2")
  endforeach()
  add_test(NAME cli.replay_out_writes_the_trace
    COMMAND bash -c [[d=$(mktemp -d) && "$1" replay "$2" --out "$d" && head -1 "$d/trace.csv" &&
                     head -1 "$d/series.csv" && head -1 "$d/events.csv"; rc=$?; rm -rf "$d"; exit $rc]]
            _ $<TARGET_FILE:msh> ${CMAKE_SOURCE_DIR}/scenarios/data/arroyo.yaml)
  set_tests_properties(cli.replay_out_writes_the_trace PROPERTIES LABELS integration
    PASS_REGULAR_EXPRESSION "outcome completed.*time_s,kind,source,name,value,detail.*time_s,x,y,z.*time_s,source,name,state,detail")
endif()
