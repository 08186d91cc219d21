#!/usr/bin/env bash
# Runs a command inside a fresh private network namespace whose loopback
# carries LCM multicast, so that no test traffic ever leaves the machine
# (ctest runs every integration test through this; tests/CMakeLists.txt).
# Usage: netns_run.sh COMMAND [ARGS...]   (launch_scripts/in_netns.sh does the work)
set -euo pipefail
exec "$(dirname "${BASH_SOURCE[0]}")/../../launch_scripts/in_netns.sh" "$@"
