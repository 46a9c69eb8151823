# msh_montecarlo: campaign spec, dispersions, trial seeding, parallel runner, shard/merge,
# resume. Writes its CSVs with msh_reports' CsvWriter (reports depends on nothing of ours).
if(NOT TARGET msh_reports)
  message(STATUS "msh_montecarlo: skipped (needs msh_reports)")
  return()
endif()
find_package(nlohmann_json REQUIRED)
file(GLOB MSH_MONTECARLO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
msh_library(msh_montecarlo montecarlo
  SOURCES ${MSH_MONTECARLO_SOURCES}
  DEPS msh_scenarios msh_reports Threads::Threads nlohmann_json::nlohmann_json)
