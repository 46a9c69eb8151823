#!/usr/bin/env bash
# clang-tidy 14 with the repository's .clang-tidy on every production source of a build's
# compile_commands.json (not tests, not bench, not generated code), in parallel. Exits non-zero
# on any diagnostic (WarningsAsErrors) and names the file and check.
# Usage: scripts/tidy.sh [BUILD_DIR]   (default build/clang)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/clang}
db=$build/compile_commands.json
[[ -f $db ]] || { echo "tidy.sh: $db not found (configure the build first)" >&2; exit 2; }
root=$(pwd)
python3 - "$db" "$root" > "$build/tidy-files.txt" <<'PY'
import json, sys
db, root = sys.argv[1], sys.argv[2] + "/"
areas = ("autonomy", "engine", "vehicle", "terrain", "scenarios", "montecarlo", "reports",
         "hardware", "config", "apps")
files = sorted({e["file"] for e in json.load(open(db))
                if e["file"].startswith(root) and e["file"][len(root):].split("/")[0] in areas})
print("\n".join(files))
PY
n=$(wc -l < "$build/tidy-files.txt")
echo "tidy.sh: $n sources"
# clang-tidy's own "N warnings generated" chatter goes to stderr: kept in a log, not printed.
if ! xargs -P "$(nproc)" -n 4 clang-tidy-14 -p "$build" --quiet < "$build/tidy-files.txt" \
    2> "$build/tidy-stderr.log"; then
  echo "tidy.sh: clang-tidy found the diagnostics above (or failed: see $build/tidy-stderr.log)" >&2
  exit 1
fi
echo "tidy.sh: clean"
