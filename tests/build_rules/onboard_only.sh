#!/usr/bin/env bash
# DESIGN.md "Verdicts": the autonomy's telemetry is built from sensor- and estimator-model
# outputs only. Fails (exit 1, naming file:line) when one of FILES calls an accessor of the
# simulator's true state: truth(), battery() / battery_truth() (the true pack),
# state_of_charge(), error() (the estimator's true error), contact(). Comments are not read.
# Trial.AutonomyIsBlindToTruth checks the same at run time.
set -euo pipefail
bad=0
for f in "$@"; do
  if sed 's://.*$::' "$f" | grep -nE '(\.|->)(truth|battery|battery_truth|state_of_charge|error|contact)\(\)' |
      sed "s|^|$f:|"; then
    bad=1
  fi
done
if ((bad)); then
  echo "onboard_only.sh: the files above read the simulator's true state" >&2
  exit 1
fi
echo "onboard_only.sh: $# files read only onboard outputs"
