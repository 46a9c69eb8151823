# Cross build for the VOXL2 (aarch64 Linux) with Debian's g++-aarch64-linux-gnu and arm64
# multiarch packages (scripts/install-cross.sh installs both). Used by the CMake preset
# "aarch64": cmake --preset aarch64 && cmake --build --preset aarch64.
#
# No sysroot: Debian's cross compiler already searches /usr/aarch64-linux-gnu (its libc) and
# /usr/lib/aarch64-linux-gnu (multiarch -dev packages). Arch-independent headers (Eigen,
# nlohmann-json, and the headers of yaml-cpp, PCL, FLANN whose arm64 -dev packages cannot be
# co-installed with the amd64 ones) come from /usr/include, shared with the native build.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

# Libraries and packages only from the target's places; programs (protoc, ...) from the host.
# The root "/" stays in the list so that arch-independent CMake packages under /usr/share
# (Eigen3, nlohmann_json) are found; library searches use CMAKE_LIBRARY_ARCHITECTURE, so they
# look in /usr/lib/aarch64-linux-gnu and never in /usr/lib/x86_64-linux-gnu.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr/lib/aarch64-linux-gnu /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# pkg-config: the arm64 .pc files only.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)

# Cross-built tests run under user-mode QEMU (Debian's qemu-user); -L points it at the arm64
# dynamic loader and libc.
find_program(MSH_QEMU_AARCH64 NAMES qemu-aarch64 qemu-aarch64-static)
if(MSH_QEMU_AARCH64)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${MSH_QEMU_AARCH64} -L /usr/aarch64-linux-gnu)
endif()

# Packages whose arm64 -dev package cannot be co-installed with the native one: shims that
# point at the arm64 runtime libraries (see aarch64-shims/README.md).
set(_msh_shims ${CMAKE_CURRENT_LIST_DIR}/aarch64-shims)
set(yaml-cpp_DIR ${_msh_shims}/yaml-cpp CACHE PATH "aarch64 shim (libyaml-cpp-dev:arm64 conflicts)")
set(PCL_DIR ${_msh_shims}/PCL CACHE PATH "aarch64 shim (libpcl-dev:arm64 conflicts)")
set(OpenCV_DIR ${_msh_shims}/OpenCV CACHE PATH "aarch64 shim (libopencv-dev:arm64 conflicts)")
