#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the simulated NIST
# trials (launch_scripts/run_all_trials.sh: one private network namespace per
# trial) and prints one table with where the reports, plots and video are.
# Arguments go to run_all_trials.sh (OUTDIR, --tracker, --mode, --scenarios).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/build.sh
exec launch_scripts/run_all_trials.sh "$@"
