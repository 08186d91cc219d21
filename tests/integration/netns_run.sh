#!/usr/bin/env bash
# Runs a command inside a fresh private network namespace whose loopback
# carries LCM multicast, so that no test traffic ever leaves the machine.
# Usage: netns_run.sh COMMAND [ARGS...]
set -euo pipefail
if [[ "${SSM_IN_NETNS:-}" == 1 ]]; then exec "$@"; fi
exec unshare --net -- env SSM_IN_NETNS=1 bash -c '
  set -e
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo
  exec "$@"' netns_run "$@"
