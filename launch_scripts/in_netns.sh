#!/usr/bin/env bash
# in_netns.sh COMMAND [ARGS...]
#
# Runs COMMAND inside a fresh private network namespace (unshare --net, needs
# root) whose loopback carries LCM multicast: lo up, multicast on, and the
# 224.0.0.0/4 route on lo, so that no LCM traffic ever leaves the machine.
# COMMAND runs with SSM_IN_NETNS=1; when that is already set (we are inside
# such a namespace), COMMAND runs as it is. A script that re-executes itself
# here checks SSM_IN_NETNS first:
#   [[ "${SSM_IN_NETNS:-}" == 1 ]] || exec launch_scripts/in_netns.sh "$0" "$@"
set -euo pipefail
if [[ "${SSM_IN_NETNS:-}" == 1 ]]; then exec "$@"; fi
exec unshare --net -- env SSM_IN_NETNS=1 bash -c '
  set -e
  ip link set lo up
  ip link set lo multicast on
  ip route add 224.0.0.0/4 dev lo
  exec "$@"' in_netns "$@"
