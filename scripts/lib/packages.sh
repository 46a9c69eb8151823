# Sourced by install-deps.sh and install-cross.sh: which packages are missing, and apt as root.
# installed PKG[:ARCH]: PKG is installed for ARCH (default: the native one) or as Arch: all.
# (A plain dpkg-query of a Multi-Arch package prints one status per installed architecture.)
native_arch=$(dpkg --print-architecture 2>/dev/null || echo none)
installed() {
  local arch=$native_arch
  [[ "$1" == *:* ]] && arch=${1##*:}
  dpkg-query -W -f='${Status} ${Architecture}\n' "$1" 2>/dev/null |
    grep -qE "^install ok installed ($arch|all)\$"
}
# missing_packages PKG[:ARCH]...: sets the array `missing` to those of the PKGs not installed.
missing_packages() {
  missing=()
  local p
  for p in "$@"; do
    installed "$p" || missing+=("$p")
  done
}
# as_root CMD...: runs CMD as root (through sudo unless we are root), apt without questions.
as_root() {
  export DEBIAN_FRONTEND=noninteractive
  if [[ $(id -u) -ne 0 ]]; then sudo "$@"; else "$@"; fi
}
