#!/usr/bin/env bash
# The README's test command: install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh --with-browser
./build.sh release
ctest --preset release --output-on-failure -j "$(nproc)" "$@"
