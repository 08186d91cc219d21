#!/usr/bin/env bash
# launch_scripts/run_trial.sh end to end with the real ssm_sim, ssm_logger and
# ssm_report, and stand-ins (health_beacon --process NAME) for scanner_driver,
# tracker, robot_bridge and ssm_monitor, so that the runner's own work is tested
# before (or without) the pipeline: private namespace, background phase (the stub
# tracker writes the file), start order with waits, the scenario played for
# duration_s, stop, report, exit code; then a stub tracker that crashes mid-trial
# must make the runner exit 1 and name it. A missing binary must exit 2.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
need_bins skip ssm_sim ssm_logger ssm_report ssm_health_wait health_beacon ssm_logtool
need_python_yaml
make_work ssm_run_trial_test

# A short scenario: the reference cell, the standing mannequin, 14 s.
shorten_scenario "$SRC/config/scenarios/test_standing.yaml" "$work/scenario.yaml" 14 stub_trial

stubs=$work/bin
mkdir -p "$stubs"
for b in ssm_sim ssm_logger ssm_report ssm_health_wait ssm_viewer; do
  [[ -x $BIN/$b ]] && ln -s "$BIN/$b" "$stubs/$b"
done
stub() {  # stub NAME BODY
  printf '#!/usr/bin/env bash\nB=%q\n%s\n' "$BIN" "$2" >"$stubs/$1"
  chmod +x "$stubs/$1"
}
stub scanner_driver 'echo "stub scanner_driver $*"; exec "$B/health_beacon" --process scanner_driver --name "$2"'
stub robot_bridge 'echo "stub robot_bridge $*"; exec "$B/health_beacon" --process robot_bridge --name bridge'
stub ssm_monitor 'echo "stub ssm_monitor $*"; exec "$B/health_beacon" --process ssm_monitor --name monitor'
stub tracker '
echo "stub tracker $*"
while [[ $# -gt 0 ]]; do
  case $1 in --record-background) sleep 0.5; echo "background: stub" >"$2"; exit 0 ;; esac
  shift
done
if [[ -n ${STUB_TRACKER_CRASH_S:-} ]]; then
  exec "$B/health_beacon" --process tracker --name legs --exit-after-s "$STUB_TRACKER_CRASH_S" --exit-code 3
fi
exec "$B/health_beacon" --process tracker --name legs'

echo "== 1. missing binary: exit 2, named"
set +e
out=$("$SRC/launch_scripts/run_trial.sh" "$work/scenario.yaml" "$work/none" --bin "$BIN/nonexistent" 2>&1)
rc=$?
set -e
[[ $rc == 2 ]] || fail "missing bin dir: exit $rc"
mkdir -p "$work/partial" && ln -s "$BIN/ssm_sim" "$work/partial/ssm_sim"
set +e
out=$("$SRC/launch_scripts/run_trial.sh" "$work/scenario.yaml" "$work/none" --bin "$work/partial" 2>&1)
rc=$?
set -e
echo "$out"
[[ $rc == 2 ]] || fail "missing binaries: exit $rc, want 2"
grep -q "missing binaries.*scanner_driver tracker robot_bridge ssm_monitor ssm_logger" <<<"$out" || fail "missing binaries not named"

echo "== 2. a whole (stub) trial"
start=$(date +%s)
"$SRC/launch_scripts/run_trial.sh" "$work/scenario.yaml" "$work/ok" --bin "$stubs" --mode dynamic --frames 10 \
  || fail "stub trial failed (exit $?)"
took=$(( $(date +%s) - start ))
echo "trial took $took s"
[[ $took -ge 12 ]] || fail "the trial did not last the scenario's duration_s (14 s)"
for f in trial.lcm report.json background.yaml processes/trial/sim.log processes/trial/tracker.log \
         processes/trial/monitor.log processes/background/tracker_bg.log; do
  [[ -s $work/ok/$f ]] || fail "missing $work/ok/$f"
done
ls "$work/ok"/*.png >/dev/null || fail "no plots"
grep -q -- "--mode dynamic" "$work/ok/processes/trial/monitor.log" || fail "monitor not started with --mode dynamic"
grep -q -- "--impl legs --background $work/ok/background.yaml" "$work/ok/processes/trial/tracker.log" \
  || fail "tracker not started with its background"
"$BIN/ssm_logtool" info "$work/ok/trial.lcm" | tee "$work/info.txt"
grep -qE '^GROUND_TRUTH ' "$work/info.txt" || fail "no GROUND_TRUTH recorded"
grep -qE '^HEALTH ' "$work/info.txt" || fail "no HEALTH recorded"
python3 - "$work/ok/report.json" <<'EOF' || fail "report.json lacks the summary"
import json, sys
s = json.load(open(sys.argv[1]))["summary"]
print("summary:", s)
sys.exit(0 if s["failures"] == 0 and "robot_travel_m" in s else 1)
EOF

echo "== 3. the tracker crashes mid-trial: exit 1, named"
shorten_scenario "$work/scenario.yaml" "$work/short.yaml" 8
set +e
out=$(STUB_TRACKER_CRASH_S=1.5 "$SRC/launch_scripts/run_trial.sh" "$work/short.yaml" "$work/crash" --bin "$stubs" --frames 10 2>&1)
rc=$?
set -e
echo "$out" | tail -15
[[ $rc == 1 ]] || fail "crashing tracker: exit $rc, want 1"
grep -q "process tracker: crashed (exit 3)" <<<"$out" || fail "the crash is not named"
pgrep -f "health_beacon --process" && fail "stub processes left running"
echo PASS
