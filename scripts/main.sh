#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the simulated NIST
# trials (launch_scripts/run_all_trials.sh) and prints where the reports and
# plots are. Until the full pipeline exists it runs the logger demo instead and
# says so.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/build.sh
if [[ -x launch_scripts/run_all_trials.sh ]]; then
  exec launch_scripts/run_all_trials.sh "$@"
fi
echo "NOTE: the simulated NIST trials are not in this build yet; running the logger demo instead."
exec launch_scripts/demo_logger.sh "$@"
