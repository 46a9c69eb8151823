#!/usr/bin/env bash
# The README's test command: install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh --with-browser
# The aarch64 cross toolchain and arm64 libraries: with them the release build also cross-builds
# msh-voxl2 for aarch64 (cmake/MshVoxl2Aarch64.cmake), which hil.arroyo_aarch64 flies under
# qemu-aarch64. If they cannot be installed here, that one test is skipped and says why.
if ! scripts/install-cross.sh; then
  echo "test.sh: the aarch64 cross toolchain could not be installed:" \
       "hil.arroyo_aarch64 will be skipped" >&2
fi
./build.sh release
ctest --preset release --output-on-failure -j "$(nproc)" "$@"
