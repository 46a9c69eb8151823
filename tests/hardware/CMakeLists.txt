msh_test(mavlink_codec_tests
  SOURCES mavlink_definitions_test.cpp mavlink_codec_test.cpp mavlink_parser_test.cpp
          mavlink_fuzz_replay_test.cpp fuzz_mavlink_parser.cpp
  LIBS msh_mavlink)

# libFuzzer target: only with clang, which ships -fsanitize=fuzzer (not part of ctest; run
# e.g. `fuzz_mavlink_parser -max_total_time=60`).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
  check_cxx_source_compiles(
    "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }"
    MSH_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(MSH_HAVE_LIBFUZZER)
    # The codec is compiled into the target itself so that libFuzzer's coverage
    # instrumentation sees the parser (msh_mavlink is built without it).
    get_target_property(_mavlink_sources msh_mavlink SOURCES)
    list(TRANSFORM _mavlink_sources PREPEND ${CMAKE_SOURCE_DIR}/hardware/)
    add_executable(fuzz_mavlink_parser fuzz_mavlink_parser.cpp ${_mavlink_sources})
    target_compile_definitions(fuzz_mavlink_parser PRIVATE MSH_LIBFUZZER)
    target_compile_options(fuzz_mavlink_parser PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_mavlink_parser PRIVATE -fsanitize=fuzzer,address,undefined)
    target_include_directories(fuzz_mavlink_parser PRIVATE
      $<TARGET_PROPERTY:msh_mavlink,INTERFACE_INCLUDE_DIRECTORIES>)
    target_link_libraries(fuzz_mavlink_parser PRIVATE msh_warnings)
  endif()
endif()

msh_test(mavlink_transport_tests
  SOURCES transport_test.cpp ned_enu_test.cpp
  LIBS msh_mavlink Eigen3::Eigen)

if(TARGET msh_hardware)
  msh_test(hardware_connector_tests
    SOURCES px4_mavlink_connector_test.cpp
    LIBS msh_hardware)
  msh_test(hardware_memory_tests
    SOURCES resident_memory_test.cpp
    LIBS msh_hardware)
endif()
