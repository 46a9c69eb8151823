# Sourced by install-deps.sh and install-cross.sh.
# installed PKG[:ARCH]: PKG is installed for ARCH (default: the native one) or as Arch: all.
# (A plain dpkg-query of a Multi-Arch package prints one status per installed architecture.)
native_arch=$(dpkg --print-architecture 2>/dev/null || echo none)
installed() {
  local arch=$native_arch
  [[ "$1" == *:* ]] && arch=${1##*:}
  dpkg-query -W -f='${Status} ${Architecture}\n' "$1" 2>/dev/null |
    grep -qE "^install ok installed ($arch|all)\$"
}
