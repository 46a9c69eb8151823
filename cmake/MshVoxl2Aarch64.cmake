# msh-voxl2 cross-built for aarch64 as part of a native build, so that `cmake --build` of the
# native build also produces the binary the HIL test `hil.arroyo_aarch64` runs under
# qemu-aarch64 (docs/decisions.md, "aarch64 msh-voxl2 in the native build").
#
# MSH_VOXL2_AARCH64: AUTO (default) builds it when the cross toolchain and the arm64 libraries
# are installed (scripts/install-cross.sh --check), ON requires them, OFF never builds it.
# The sub-build is the `aarch64` preset's configuration (same toolchain file, hardware only),
# without tests, in <build>/voxl2-aarch64; it builds only the msh-voxl2 target. Result:
#   MSH_VOXL2_AARCH64_BIN   path of the aarch64 msh-voxl2 (when built)
#   MSH_VOXL2_AARCH64_WHY   why it is not built (when not)
#   target msh_voxl2_aarch64
set(MSH_VOXL2_AARCH64 AUTO CACHE STRING "Cross-build msh-voxl2 for aarch64 here: AUTO, ON, OFF")
set_property(CACHE MSH_VOXL2_AARCH64 PROPERTY STRINGS AUTO ON OFF)
set(MSH_VOXL2_AARCH64_JOBS 0 CACHE STRING
    "Parallel jobs of the aarch64 sub-build (0: the number of cores)")

unset(MSH_VOXL2_AARCH64_BIN)
set(MSH_VOXL2_AARCH64_WHY "")
if(MSH_VOXL2_AARCH64 STREQUAL "OFF")
  set(MSH_VOXL2_AARCH64_WHY "MSH_VOXL2_AARCH64=OFF")
  return()
endif()
if(CMAKE_CROSSCOMPILING OR MSH_HARDWARE_ONLY)
  return()
endif()

find_program(MSH_QEMU_AARCH64 NAMES qemu-aarch64 qemu-aarch64-static)
execute_process(COMMAND ${PROJECT_SOURCE_DIR}/scripts/install-cross.sh --check
                RESULT_VARIABLE _msh_cross_rc ERROR_VARIABLE _msh_cross_err
                OUTPUT_QUIET ERROR_STRIP_TRAILING_WHITESPACE)
if(NOT _msh_cross_rc EQUAL 0 OR NOT MSH_QEMU_AARCH64)
  if(_msh_cross_err STREQUAL "")
    set(_msh_cross_err "install-cross.sh --check failed (${_msh_cross_rc})")
  endif()
  set(MSH_VOXL2_AARCH64_WHY
      "the aarch64 cross toolchain is not installed (${_msh_cross_err}); run scripts/install-cross.sh")
  if(MSH_VOXL2_AARCH64 STREQUAL "ON")
    message(FATAL_ERROR "MSH_VOXL2_AARCH64=ON but ${MSH_VOXL2_AARCH64_WHY}")
  endif()
  message(STATUS "aarch64 msh-voxl2: not built: ${MSH_VOXL2_AARCH64_WHY}")
  # Re-check when packages change (apt writes dpkg's status file), so that installing the
  # toolchain later turns the sub-build on at the next build without a manual reconfigure.
  if(EXISTS /var/lib/dpkg/status)
    set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                 /var/lib/dpkg/status)
  endif()
  return()
endif()

include(ExternalProject)
set(_msh_dir ${CMAKE_BINARY_DIR}/voxl2-aarch64)
set(MSH_VOXL2_AARCH64_BIN ${_msh_dir}/bin/msh-voxl2)
set(_msh_jobs ${MSH_VOXL2_AARCH64_JOBS})
if(_msh_jobs LESS_EQUAL 0)
  cmake_host_system_information(RESULT _msh_jobs QUERY NUMBER_OF_LOGICAL_CORES)
endif()
ExternalProject_Add(msh_voxl2_aarch64
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${_msh_dir}
  CMAKE_GENERATOR Ninja
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/toolchains/aarch64-linux-gnu.cmake
             -DCMAKE_BUILD_TYPE=Release -DMSH_HARDWARE_ONLY=ON -DMSH_BUILD_TESTS=OFF
             -DMSH_BUILD_BENCH=OFF
  BUILD_COMMAND ${CMAKE_COMMAND} --build ${_msh_dir} --target msh-voxl2 --parallel ${_msh_jobs}
  BUILD_ALWAYS ON
  BUILD_BYPRODUCTS ${MSH_VOXL2_AARCH64_BIN}
  INSTALL_COMMAND ""
  USES_TERMINAL_BUILD ON)
message(STATUS "aarch64 msh-voxl2: built in ${_msh_dir} (qemu: ${MSH_QEMU_AARCH64})")
