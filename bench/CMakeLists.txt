find_package(benchmark REQUIRED)
# msh_bench(<name> SOURCES ... LIBS ...): a Google Benchmark executable in <build>/bench.
function(msh_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main
                                        msh_warnings)
  target_compile_definitions(${name} PRIVATE MSH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

msh_bench(engine_bench SOURCES engine_bench.cpp LIBS msh_engine)
file(GLOB MSH_BENCH_CMAKE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f IN LISTS MSH_BENCH_CMAKE)
  include(${f})
endforeach()
