#!/usr/bin/env bash
# Installs, from Debian's packages, whatever msh needs and is missing.
# Idempotent: checks with dpkg-query first and calls apt only when something is missing.
# Usage: scripts/install-deps.sh [--with-browser] [--with-cross]
set -euo pipefail

pkgs=(
  build-essential cmake ninja-build pkg-config ccache
  libeigen3-dev libode-dev libopencv-dev libpcl-dev liboctomap-dev libgdal-dev gdal-bin
  libyaml-cpp-dev libtinyxml2-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
)
for arg in "$@"; do
  case "$arg" in
    --with-browser) pkgs+=(chromium) ;;
    --with-cross) pkgs+=(g++-aarch64-linux-gnu qemu-user) ;;
    *) echo "install-deps.sh: unknown option '$arg'" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${pkgs[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "install-deps.sh: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
