#!/usr/bin/env bash
# scanner_driver under faults (scanner_driver/README.md, docs/DESIGN.md#reliability-and-security-rules), inside the private
# network namespace (netns_run.sh):
#  1. a hostile scanner (fake_cola_server.py) sends valid scans mixed with
#     garbage, truncated, wrong-count, non-hex, huge-count, oversized and
#     split telegrams -> exactly the valid scans are published, each whole
#     (1081 beams, every range = the value sent for its seq), and HEALTH
#     counts exactly the malformed telegrams;
#  2. ssm_sim is killed mid-stream (SIGKILL) and restarted 2 s later -> the
#     driver reports the loss in HEALTH (connected 0, level ERROR, the gap),
#     reconnects with backoff, and streams at 25 Hz again.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
export LCM_DEFAULT_URL=$LOCAL_LCM_URL
make_work ssm_scanner_faults
FAIL_TAIL=20
cd "$SRC"

echo "== 1. hostile scanner: garbage, split and malformed telegrams"
start_bg logger1 "$BIN/ssm_logger" -o "$work/fake.lcm" --channels 'SCAN_fake|HEALTH'
wait_for "$work/logger1.err" "recording to"
start_bg --out fake python3 "$SRC/tests/integration/fake_cola_server.py" 2190 "$work/summary.json"
wait_for "$work/fake.out" listening
start_bg driver1 "$BIN/scanner_driver" --id fake --host 127.0.0.1 --port 2190 --key-file "$SRC/config/keys/demo_cell.key"
wait_ok fake "the fake server"
sleep 0.6  # at least two HEALTH periods after the last byte
stop_bg driver1   # scanner_driver
sleep 0.2
stop_bg logger1
"$BIN/ssm_logtool" dump "$work/fake.lcm" | python3 -c '
import json, sys
summary = json.load(open(sys.argv[1]))
scans, health = [], []
for line in sys.stdin:
    ev = json.loads(line)
    if ev["channel"] == "SCAN_fake":
        scans.append(ev["msg"])
    elif ev["channel"] == "HEALTH" and ev["msg"]["process"] == "scanner_driver":
        health.append(dict(zip(ev["msg"]["metric_names"], ev["msg"]["metric_values"])))
seqs = [m["seq"] for m in scans]
print("published seqs", seqs, "; valid sent", summary["valid"])
assert seqs == summary["valid"], "published scans are not exactly the valid ones"
for m in scans:
    assert m["nranges"] == 1081 and len(m["ranges_m"]) == 1081, "seq %d: %d beams" % (m["seq"], m["nranges"])
    want = (1000 + m["seq"]) / 1000.0
    assert all(abs(r - want) < 1e-6 for r in m["ranges_m"]), "seq %d: ranges are not all %g" % (m["seq"], want)
    assert m["scanner_id"] == "fake"
    assert m["utime"] > 1.6e15, "utime is not host time"
malformed = max(h.get("malformed_telegrams", 0) for h in health)
print("HEALTH malformed_telegrams", malformed, "; malformed sent", summary["malformed"],
      "; garbage_bytes", max(h.get("garbage_bytes", 0) for h in health),
      "; device_errors", max(h.get("device_errors", 0) for h in health))
assert malformed == summary["malformed"], "HEALTH does not count every malformed telegram"
assert max(h.get("device_errors", 0) for h in health) == 1
' "$work/summary.json" || fail "hostile scanner check"
grep -q "malformed telegram" "$work/driver1.err" || fail "driver did not log the malformed telegrams"

echo "== 2. scanner server killed mid-stream, back 2 s later"
start_bg logger2 "$BIN/ssm_logger" -o "$work/kill.lcm" --channels 'SCAN_left|HEALTH'
wait_for "$work/logger2.err" "recording to"
start_bg sim1 "$BIN/ssm_sim" --scenario config/scenarios/test_standing.yaml
wait_for "$work/sim1.err" "serving cola-a on .*:2111"
start_bg driver2 "$BIN/scanner_driver" --id left --host 127.0.0.1 --port 2111 --key-file "$SRC/config/keys/demo_cell.key"
sleep 3
kill -KILL "$sim1_pid"; wait "$sim1_pid" 2>/dev/null || true
sleep 2
start_bg sim2 "$BIN/ssm_sim" --scenario config/scenarios/test_standing.yaml
sleep 4.5
stop_bg driver2   # scanner_driver
sleep 0.2
stop_bg logger2
kill -INT "$sim2_pid" 2>/dev/null || true
"$BIN/ssm_logtool" dump "$work/kill.lcm" | python3 -c '
import json, sys
scans, health = [], []
for line in sys.stdin:
    ev = json.loads(line)
    if ev["channel"] == "SCAN_left":
        scans.append((ev["utime"], ev["msg"]))
    elif ev["channel"] == "HEALTH" and ev["msg"]["process"] == "scanner_driver":
        h = dict(zip(ev["msg"]["metric_names"], ev["msg"]["metric_values"]))
        health.append((ev["utime"], ev["msg"]["level"], ev["msg"]["status_text"], h))
arrivals = [t for t, _ in scans]
gaps = [(b - a) * 1e-6 for a, b in zip(arrivals, arrivals[1:])]
i = max(range(len(gaps)), key=lambda k: gaps[k])
gap = gaps[i]
before, after = scans[: i + 1], scans[i + 1 :]
print(f"{len(before)} scans before the kill, a {gap:.2f} s gap, {len(after)} after")
assert 1.8 < gap < 4.5, f"gap {gap:.2f} s, want the 2 s outage plus backoff"
assert len(before) > 40 and len(after) > 25
assert all(g < 0.5 for k, g in enumerate(gaps) if k != i), "a second outage"
span = (after[-1][0] - after[0][0]) * 1e-6
rate = (len(after) - 1) / span
print(f"after the reconnect: {rate:.2f} Hz")
assert abs(rate - 25) < 1.5
# utime stays on the host clock across the device restart (its clock starts over).
assert after[0][1]["device_utime"] < before[-1][1]["device_utime"], "the restarted device clock should start over"
du = (after[0][1]["utime"] - before[-1][1]["utime"]) * 1e-6
assert abs(du - gap) < 0.1, f"utime jumped {du:.2f} s over a {gap:.2f} s gap"
t_kill, t_back = before[-1][0], after[0][0]
# Between the loss and the reconnect (which precedes the first scan by < 0.1 s).
down = [h for h in health if t_kill + 0.05e6 < h[0] < t_back - 0.1e6]
assert len(down) >= 5, "too few HEALTH reports during the outage"
assert all(h[3]["connected"] == 0 and h[1] == 2 for h in down), "HEALTH does not show the outage"
print("during the outage:", down[-1][2])
up = [h for h in health if h[0] > t_back + 0.3e6]
assert up and up[-1][3]["connected"] == 1, "not connected after the reconnect"
assert sum(h[1] == 0 for h in up) >= 0.8 * len(up), "not healthy after the reconnect"
last = up[-1][3]
print("after:", up[-1][2], "; reconnects", last["reconnects"], "; last_gap_s", round(last["last_gap_s"], 3),
      "; connect_failures", last["connect_failures"])
assert last["reconnects"] == 1 and last["disconnects"] == 1 and last["connect_failures"] >= 1
assert abs(last["last_gap_s"] - gap) < 0.05
assert last["malformed_telegrams"] == 0
' || fail "kill/restart check"
echo PASS
