#!/usr/bin/env bash
# A tracker host whose clock is 0.3 s ahead or behind (docs/time.md), with the
# real ssm_monitor (shipped nist.yaml, static mode, max_clock_skew_s 0.05) over
# real LCM. monitor_feed publishes the signed tracks, occlusion map and robot
# circles of the scripted walk-in (see test_monitor_process.sh) under libfaketime
# (FAKETIME_DONT_FAKE_MONOTONIC=1: only the wall clock is off, as on a real host):
#   +0.3 s: its data would look 0.3 s younger than it is. The monitor must
#           never treat it as fresh: every command after the first second is
#           STOP naming the clock skew.
#   -0.3 s: the monitor corrects the ages by the estimated offset, so the
#           walk-in behaves as with agreeing clocks: STOP before the contact
#           threshold, RESUME before and after (raw ages would be 0.3 s more:
#           the static S and the stale timeouts would differ).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
need_bins fail ssm_monitor monitor_feed
command -v faketime >/dev/null || fail "faketime missing (apt-get install faketime)"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
make_work ssm_monitor_clock_skew
FAIL_TAIL=20
key=$SRC/config/keys/demo_cell.key
[[ $(faketime -f '+300s' date +%s) -ge $(($(date +%s) + 299)) ]] || fail "libfaketime does not work here"

start_bg monitor "$BIN/ssm_monitor" --config "$SRC/config/ssm_monitor/nist.yaml" --mode static
sleep 0.3
kill -0 "$monitor_pid" || fail "ssm_monitor died at start"

echo "== 1. the tracker's and bridge's host 0.3 s ahead: STOP naming the clock skew"
FAKETIME_DONT_FAKE_MONOTONIC=1 faketime -f '+0.3s' "$BIN/monitor_feed" --key "$key" --seconds 4 \
  --expect-stop "clock skew: sender 'tracker' on TRACKS is 0.3" | tee "$work/ahead.out" ||
  fail "ahead: not every command was a STOP naming the clock skew"
grep -q "clock skew" "$work/monitor.err" || fail "the monitor's log does not name the clock skew"

echo "== 2. 0.3 s behind: the ages are corrected, the scenario runs as with one clock"
sleep 2.5  # the skew estimate's window (2 s) forgets the fast clock
FAKETIME_DONT_FAKE_MONOTONIC=1 faketime -f '-0.3s' "$BIN/monitor_feed" --key "$key" --seconds 14 \
  --max-gap-ms 300 --min-rate-hz 18 --contact-m 1.15 | tee "$work/behind.out" ||
  fail "behind: monitor_feed checks failed"
kill -TERM "$monitor_pid"
wait_ok monitor ssm_monitor
echo PASS
