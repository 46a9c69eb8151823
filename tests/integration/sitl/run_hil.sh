#!/usr/bin/env bash
# Hardware-in-the-loop harness: `msh sitl` on a loopback port + a companion process (msh-voxl2,
# native or under qemu-aarch64) flying it; checks the simulator's ground-truth verdict.
#
#   run_hil.sh --msh BIN --scenario YAML [--speed X] [--duration S] [--link-kill-at S]
#              [--expect OUTCOME[,OUTCOME...]] [--companion-rc N] [--settle S] [--out DIR]
#              -- COMPANION [ARGS...]
#
# Every "{PORT}" in the companion's arguments becomes the port `msh sitl` bound (it binds an
# ephemeral port, so tests can run in parallel). The companion runs until it exits (bounded by
# the duration + 30 s); then the simulator gets `--settle` seconds (default 5, for PX4's
# auto-disarm) and SIGINT, and prints its verdict. Exit 0 when the verdict's outcome is one of
# --expect (default landed_safe) and, with --companion-rc, the companion exited with N;
# 1 otherwise; 2 for bad usage. sitl.out, companion.out, verdict.json, trace.csv go to --out
# (default: a temporary directory, kept on failure).
set -u

msh="" scenario="" speed=1 duration=600 kill_at="" expect="landed_safe" companion_rc=""
settle=5 out=""
usage() { echo "usage: $0 --msh BIN --scenario YAML [options] -- COMPANION [ARGS...]" >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --msh) msh="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    --speed) speed="$2"; shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --link-kill-at) kill_at="$2"; shift 2 ;;
    --expect) expect="$2"; shift 2 ;;
    --companion-rc) companion_rc="$2"; shift 2 ;;
    --settle) settle="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --) shift; break ;;
    *) echo "$0: unknown option '$1'" >&2; usage ;;
  esac
done
[ -n "$msh" ] && [ -n "$scenario" ] && [ $# -gt 0 ] || usage
[ -x "$msh" ] || { echo "$0: --msh '$msh' is not executable" >&2; exit 2; }
[ -f "$scenario" ] || { echo "$0: --scenario '$scenario' does not exist" >&2; exit 2; }
if [ -z "$out" ]; then out="$(mktemp -d "${TMPDIR:-/tmp}/msh-hil.XXXXXX")"; fi
mkdir -p "$out" || exit 2

sitl_args=(sitl "$scenario" --mavlink udp:127.0.0.1:0 --speed "$speed" --duration "$duration"
           --out "$out/verdict.json" --trace "$out/trace.csv")
[ -n "$kill_at" ] && sitl_args+=(--link-kill-at "$kill_at")
"$msh" "${sitl_args[@]}" > "$out/sitl.out" 2>&1 &
sitl_pid=$!
cleanup() { kill -INT "$sitl_pid" 2> /dev/null; }
trap cleanup EXIT

# Wait for "listening on ... (port N)".
port=""
for _ in $(seq 1 300); do
  port="$(sed -n 's/.*listening on .*(port \([0-9]*\)).*/\1/p' "$out/sitl.out" | head -n 1)"
  [ -n "$port" ] && break
  kill -0 "$sitl_pid" 2> /dev/null || break
  sleep 0.1
done
if [ -z "$port" ]; then
  echo "$0: msh sitl did not start:" >&2; cat "$out/sitl.out" >&2; exit 1
fi
echo "hil: msh sitl on 127.0.0.1:$port (output in $out)"

companion=()
for a in "$@"; do companion+=("${a//\{PORT\}/$port}"); done
timeout --signal=INT --kill-after=70 "$((${duration%.*} + 30))" "${companion[@]}" \
  > "$out/companion.out" 2>&1
rc=$?
echo "hil: companion exited with $rc"

sleep "$settle"
kill -INT "$sitl_pid" 2> /dev/null
wait "$sitl_pid"
trap - EXIT
verdict="$(cat "$out/verdict.json" 2> /dev/null)"
echo "hil: verdict $verdict"
ok=1
outcome="$(printf '%s' "$verdict" | sed -n 's/.*"outcome":"\([a-z_]*\)".*/\1/p')"
IFS=',' read -r -a wanted <<< "$expect"
match=0
for w in "${wanted[@]}"; do [ "$outcome" = "$w" ] && match=1; done
if [ "$match" != 1 ]; then
  echo "hil: FAIL: outcome '$outcome', expected $expect" >&2; ok=0
fi
if [ -n "$companion_rc" ] && [ "$rc" != "$companion_rc" ]; then
  echo "hil: FAIL: companion exit code $rc, expected $companion_rc" >&2; ok=0
fi
if [ "$ok" != 1 ]; then
  echo "--- companion ---" >&2; tail -n 40 "$out/companion.out" >&2
  echo "--- sitl trace ---" >&2; tail -n 40 "$out/trace.csv" >&2
  exit 1
fi
echo "hil: PASS"
exit 0
