#!/usr/bin/env bash
# The README's main job: install what is missing, build release, run the default Monte Carlo
# campaign on the default scenario (scenarios/data/campaigns/default.yaml), writing its CSVs,
# summary.json and report.html to out/default/.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
./build.sh release
# Re-run from scratch each time (`msh campaign --resume --out DIR` continues an interrupted one).
rm -rf out/default
build/release/bin/msh campaign scenarios/data/campaigns/default.yaml --out out/default "$@"
