#!/usr/bin/env bash
# The README's main job: install what is missing, build release, run the default campaign.
set -euo pipefail
cd "$(dirname "$0")"
scripts/install-deps.sh
./build.sh release
msh=build/release/bin/msh
if "$msh" campaign --help >/dev/null 2>&1 && [[ -f scenarios/data/campaigns/default.yaml ]]; then
  "$msh" campaign scenarios/data/campaigns/default.yaml --out out/default "$@"
else
  # The Monte Carlo campaign is not built yet: the richest job that exists is the engine
  # kernel benchmark.
  echo "run.sh: the Monte Carlo campaign is not built yet; running the engine benchmark instead" >&2
  build/release/bench/engine_bench --benchmark_min_time=0.05
fi
