# libFuzzer targets (clang only: -fsanitize=fuzzer). Not ctests: .ci/run runs each for a
# bounded time from the clang build (`fuzz_<name> -max_total_time=N CORPUS`), seeded from
# tests/fuzz/corpus/<name>/. The sources under test are compiled into each target, so that
# libFuzzer's coverage instrumentation sees them (the libraries are built without it); the rest
# links from the normal libraries.
#
# msh_fuzzer(<name> SOURCE <target.cpp> INSTRUMENT <sources...> LIBS <libs...>)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  return()
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
check_cxx_source_compiles(
  "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }"
  MSH_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT MSH_HAVE_LIBFUZZER)
  return()
endif()

function(msh_fuzzer name)
  cmake_parse_arguments(ARG "" "SOURCE" "INSTRUMENT;LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${ARG_SOURCE} ${ARG_INSTRUMENT})
  target_compile_definitions(${name} PRIVATE MSH_LIBFUZZER ${ARG_DEFINES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} msh_warnings)
endfunction()

if(TARGET msh_mavlink)
  get_target_property(_sources msh_mavlink SOURCES)
  list(TRANSFORM _sources PREPEND ${CMAKE_SOURCE_DIR}/hardware/)
  msh_fuzzer(fuzz_mavlink_parser SOURCE ${CMAKE_SOURCE_DIR}/tests/hardware/fuzz_mavlink_parser.cpp
             INSTRUMENT ${_sources} LIBS msh_mavlink)
endif()

if(TARGET msh_autonomy)
  msh_fuzzer(fuzz_mission_plan SOURCE fuzz_mission_plan.cpp
             INSTRUMENT ${CMAKE_SOURCE_DIR}/autonomy/mission/mission_parser.cpp
                        ${CMAKE_SOURCE_DIR}/autonomy/mission/plan_document.cpp
                        ${CMAKE_SOURCE_DIR}/autonomy/mission/plan_format_msh.cpp
                        ${CMAKE_SOURCE_DIR}/autonomy/mission/qgc_plan_import.cpp
                        ${CMAKE_SOURCE_DIR}/autonomy/mission/plan_writer.cpp
                        ${CMAKE_SOURCE_DIR}/autonomy/mission/local_tangent_plane.cpp
                        ${CMAKE_SOURCE_DIR}/config/reader.cpp
             LIBS msh_autonomy)
  file(GLOB _bt_sources ${CMAKE_SOURCE_DIR}/autonomy/bt/*.cpp)
  msh_fuzzer(fuzz_bt_xml SOURCE fuzz_bt_xml.cpp INSTRUMENT ${_bt_sources} LIBS msh_autonomy)
endif()

if(TARGET msh_autonomy)
  file(GLOB _fsm_sources ${CMAKE_SOURCE_DIR}/autonomy/fsm/*.cpp)
  msh_fuzzer(fuzz_config_yaml SOURCE fuzz_config_yaml.cpp
             INSTRUMENT ${CMAKE_SOURCE_DIR}/autonomy/params.cpp ${_fsm_sources}
                        ${CMAKE_SOURCE_DIR}/config/reader.cpp
             LIBS msh_autonomy DEFINES MSH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

if(TARGET msh_terrain)
  find_package(GDAL CONFIG REQUIRED)  # the importer compiled in here includes GDAL's headers
  msh_fuzzer(fuzz_dem SOURCE fuzz_dem.cpp INSTRUMENT ${CMAKE_SOURCE_DIR}/terrain/dem_importer.cpp
             LIBS msh_terrain GDAL::GDAL)
endif()

if(TARGET msh_montecarlo AND TARGET msh_scenarios)
  msh_fuzzer(fuzz_scenario_yaml SOURCE fuzz_scenario_yaml.cpp
             INSTRUMENT ${CMAKE_SOURCE_DIR}/scenarios/scenario_spec.cpp
                        ${CMAKE_SOURCE_DIR}/config/reader.cpp
                        ${CMAKE_SOURCE_DIR}/scenarios/terrain_config.cpp
                        ${CMAKE_SOURCE_DIR}/vehicle/vehicle_params.cpp
                        ${CMAKE_SOURCE_DIR}/montecarlo/campaign_spec.cpp
                        ${CMAKE_SOURCE_DIR}/montecarlo/distribution.cpp
             LIBS msh_montecarlo msh_scenarios)
endif()
