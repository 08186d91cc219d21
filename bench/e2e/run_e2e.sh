#!/usr/bin/env bash
# run_e2e.sh [--seconds N] [--out DIR] [--mode static|dynamic|directional]
#            [--tracker legs|pcl] [--frames N] [--bin DIR] [--rt]
#
# End-to-end latency benchmark (bench/e2e/README.md): the real
# processes (ssm_sim, two scanner_drivers, tracker, ssm_monitor, robot_bridge,
# ssm_logger) over real LCM multicast inside a private network namespace
# (created here unless already inside one), on config/scenarios/bench_e2e_latency.yaml
# (scanner latency 0, a mannequin crossing the monitor's thresholds every 4.2 s):
#   1. background: ssm_sim --empty + drivers + tracker --record-background
#   2. the pipeline and the logger for N seconds of scenario (default 60)
#   3. stop everything (the robot first), then e2e_latency on the log.
# --rt runs the cell real-time (SCHED_FIFO, launch key rt_priority), as a cell
# would run its safety pipeline beside other work: logger 40 (the instrument),
# sim 30 (the devices: telegrams leave on time; --send-spin-us 200, so that they
# leave within microseconds of their instant, not a VM timer wake-up late), then
# downstream above upstream, bridge 24, monitor 23, tracker 22, drivers 21 (work
# in flight finishes first). Drivers, tracker and monitor share the first CPU:
# each hand-over after the telegram's arrival wakes a thread on a CPU that is
# awake (waking a halted virtual CPU costs ~0.1 ms here). The sim, the logger and the
# bridge get the last CPU: the logger's turn on every message and the robot
# controller's work on each command stay off the path.
# Leaves DIR/trial.lcm, DIR/e2e.txt (the table), DIR/e2e.json, DIR/e2e_samples.csv,
# DIR/scenario.yaml, DIR/stalls.txt (machine stalls, stall_probe.py), DIR/machine.txt (load average before/after) and one log per
# process in DIR/processes/. Exit: 0 measured; 1 a process crashed or nothing was
# measured; 2 usage or environment. The timing target is reported, not enforced.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
usage() { sed -n '2,3p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
die() { echo "run_e2e.sh: $*" >&2; exit 2; }

seconds=60 outdir="" mode=static tracker=legs frames=30 bin=${SSM_BIN:-$root/build/bin} rt=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --seconds) seconds=${2:?--seconds needs a value}; shift 2 ;;
    --out) outdir=${2:?--out needs a value}; shift 2 ;;
    --mode) mode=${2:?--mode needs a value}; shift 2 ;;
    --tracker) tracker=${2:?--tracker needs a value}; shift 2 ;;
    --frames) frames=${2:?--frames needs a value}; shift 2 ;;
    --bin) bin=${2:?--bin needs a value}; shift 2 ;;
    --rt) rt=1; shift ;;
    -h|--help) usage ;;
    *) die "unknown argument '$1'" ;;
  esac
done
[[ $seconds =~ ^[0-9]+$ && $seconds -ge 5 ]] || die "--seconds '$seconds': want a whole number >= 5"
case $mode in static|dynamic|directional) ;; *) die "--mode '$mode': want static, dynamic or directional" ;; esac
outdir=${outdir:-/tmp/ssm_e2e}
mkdir -p "$outdir" || die "cannot create '$outdir'"
outdir=$(cd "$outdir" && pwd)
bin=$(cd "$bin" 2>/dev/null && pwd) || die "binary directory '$bin' not found (build first)"

# Private network namespace (launch_scripts/in_netns.sh): LCM multicast stays on this namespace's loopback.
if [[ "${SSM_IN_NETNS:-}" != 1 ]]; then
  [[ $(id -u) == 0 ]] || die "needs root for a private network namespace (unshare --net), or run inside one with SSM_IN_NETNS=1"
  exec "$root/launch_scripts/in_netns.sh" "$0" --seconds "$seconds" --out "$outdir" --mode "$mode" --tracker "$tracker" \
      --frames "$frames" --bin "$bin" $([[ $rt == 1 ]] && echo --rt)
fi

missing=()
for b in ssm_sim scanner_driver tracker robot_bridge ssm_monitor ssm_logger ssm_health_wait e2e_latency; do
  [[ -x $bin/$b ]] || missing+=("$b")
done
[[ ${#missing[@]} -eq 0 ]] || die "missing binaries in $bin: ${missing[*]} (cmake --build build --target ${missing[*]})"
python3 -c 'import yaml' 2>/dev/null || die "python3 with PyYAML is needed"
if [[ $rt == 1 ]]; then
  chrt -f 20 true 2>/dev/null || die "--rt: cannot set SCHED_FIFO here (chrt -f 20 failed)"
fi

# The scenario: the base file's cycle repeated to cover the run, plus 10 s so
# that the sim outlives the stop; the robot model by absolute path.
scenario=$outdir/scenario.yaml
python3 - "$root/config/scenarios/bench_e2e_latency.yaml" "$scenario" "$seconds" "$root" <<'EOF'
import sys, yaml
src, dst, seconds, root = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
d = yaml.safe_load(open(src))
d["duration_s"] = seconds + 10.0
d["robot"]["model"] = root + "/config/robots/rail7.yaml"
path = d["humans"][0]["path"]
cycle = path[1:]
period = cycle[-1]["t"] - cycle[0]["t"]
out = list(path)
k = 1
while out[-1]["t"] < d["duration_s"]:
    for p in cycle[1:]:
        out.append(dict(p, t=round(p["t"] + k * period, 6)))
    k += 1
d["humans"][0]["path"] = out
yaml.safe_dump(d, open(dst, "w"), sort_keys=False)
EOF

export LCM_DEFAULT_URL='udpm://239.255.76.67:7667?ttl=0'
launch=("$root/launch_scripts/ssm_launch")
common=(--set "SCENARIO=$scenario" --set "OUTDIR=$outdir" --set "LCM_URL=$LCM_DEFAULT_URL" --set "BIN=$bin")
# The trial runner's launch files and tracker config for the scenario's cell (one driver per scanner).
cell_out=$(python3 "$root/launch_scripts/trial_cell.py" "$scenario" "$outdir" \
  --background "$root/launch_scripts/cells/sim_background.yaml" --trial "$root/launch_scripts/cells/sim_trial.yaml")
while IFS='=' read -r key value; do [[ $key == *_CONFIG ]] && common+=(--set "$key=$value"); done <<<"$cell_out"
bg_cfg=(-c "$outdir/launch/background.yaml" "${common[@]}" --set "FRAMES=$frames")
trial_launch=$outdir/launch/trial.yaml
if [[ $rt == 1 ]]; then
  # The trial runner's launch file with each process's real-time priority.
  trial_launch=$outdir/sim_trial_rt.yaml
  python3 - "$outdir/launch/trial.yaml" "$trial_launch" <<'EOF'
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
prio = {"logger": 40, "sim": 30, "bridge": 24, "monitor": 23, "tracker": 22}
import os
cpus = sorted(os.sched_getaffinity(0))
path_cpu, side_cpu = cpus[0], cpus[-1]
for p in d["processes"]:
    p["rt_priority"] = prio.get(p["name"], 21)   # 21: the drivers
    p["cpus"] = side_cpu if p["name"] in ("logger", "bridge", "sim") else path_cpu
    if p["name"] == "sim":
        p["args"] = list(p.get("args", [])) + ["--send-spin-us", "200"]
yaml.safe_dump(d, open(sys.argv[2], "w"), sort_keys=False)
EOF
fi
trial_cfg=(-c "$trial_launch" "${common[@]}" --set "MODE=$mode"
           --set "TRACKER=$tracker" --set "FRAMES=$frames")
cd "$root"  # the launch files' config paths are relative to the project root
rm -rf "$outdir/processes" "$outdir/trial.lcm" "$outdir/background.yaml" "$outdir"/e2e.* "$outdir"/stalls*.txt

stopped=0
probe_pid=""
stop_all() {
  [[ -n $probe_pid ]] && { kill -TERM $probe_pid 2>/dev/null || true; }
  [[ $stopped == 1 ]] && return 0
  stopped=1
  "${launch[@]}" "${trial_cfg[@]}" stop >/dev/null 2>&1 || true
  "${launch[@]}" "${bg_cfg[@]}" stop >/dev/null 2>&1 || true
}
trap stop_all EXIT

{ echo "machine: $(nproc) cores, $(uname -sr); run: --seconds $seconds --mode $mode --tracker $tracker$([[ $rt == 1 ]] && echo ' --rt')"
  echo "before: $(uptime)"; } >"$outdir/machine.txt"
echo "== e2e latency: $seconds s, mode $mode, tracker $tracker$([[ $rt == 1 ]] && echo ', SCHED_FIFO') -> $outdir"
echo "-- background ($frames frames per scanner)"
if ! "${launch[@]}" "${bg_cfg[@]}" start >/dev/null ||
   ! "${launch[@]}" "${bg_cfg[@]}" wait tracker_bg --timeout-s 60 >/dev/null; then
  echo "run_e2e.sh: recording the background failed; logs in $outdir/processes/background" >&2
  exit 1
fi
"${launch[@]}" "${bg_cfg[@]}" stop >/dev/null
[[ -s $outdir/background.yaml ]] || { echo "run_e2e.sh: no background written" >&2; exit 1; }

echo "-- pipeline"
# The stall probe: a 1 ms sleeper per CPU (taskset; a stall may freeze one
# virtual CPU only) at SCHED_FIFO 1, the lowest real-time priority: it never
# delays the pipeline, yet runs before any normal process, so a gap means the
# CPU did not run at all (this VM freezes for ~100 ms now and then under load)
# or real-time work held it for more than 5 ms.
probe_fifo=(chrt -f 1)
chrt -f 1 true 2>/dev/null || probe_fifo=()
ncpu=$(nproc)
for ((cpu = 0; cpu < ncpu; cpu++)); do
  taskset -c "$cpu" "${probe_fifo[@]}" python3 "$here/stall_probe.py" "$outdir/stalls.cpu$cpu.txt" &
  probe_pid+=" $!"
done
if ! "${launch[@]}" "${trial_cfg[@]}" start >/dev/null; then
  echo "run_e2e.sh: the pipeline did not start; logs in $outdir/processes/trial" >&2
  exit 1
fi
# Every process must keep running for the whole window. The harness stays idle
# meanwhile (a status query every second, two Python start-ups, perturbed the
# pipeline's CPU); the supervisors' counts tell afterwards whether anything
# stopped or was restarted during the window.
crashed=0
end_at=$(( $(date +%s) + seconds ))
while (( $(date +%s) < end_at )); do sleep 1; done
if ! "${launch[@]}" "${trial_cfg[@]}" status --json | python3 -c '
import json, sys
bad = [r for r in json.load(sys.stdin)
       if not r.get("running") or (r.get("crashes") or 0) > 0 or (r.get("starts") or 0) != 1]
for r in bad:
    print("run_e2e.sh: process %s: %s (starts %s, crashes %s)" % (r["name"], r.get("state"), r.get("starts"),
          r.get("crashes")), file=sys.stderr)
sys.exit(1 if bad else 0)'; then
  crashed=1
fi
echo "-- stop (robot first)"
"${launch[@]}" "${trial_cfg[@]}" stop >/dev/null
stopped=1
kill -TERM $probe_pid 2>/dev/null || true
wait $probe_pid 2>/dev/null || true
cat "$outdir"/stalls.cpu*.txt >"$outdir/stalls.txt" && rm -f "$outdir"/stalls.cpu*.txt
echo "after:  $(uptime)" >>"$outdir/machine.txt"
[[ $crashed == 0 ]] || { echo "run_e2e.sh: FAIL: a process stopped during the run (logs in $outdir/processes/trial)" >&2; exit 1; }
[[ -s $outdir/trial.lcm ]] || { echo "run_e2e.sh: no trial.lcm recorded" >&2; exit 1; }

echo "-- analysis"
rc=0
"$bin/e2e_latency" "$outdir/trial.lcm" --json "$outdir/e2e.json" --csv "$outdir/e2e_samples.csv" \
  --stalls "$outdir/stalls.txt" \
  >"$outdir/e2e.txt" || rc=$?
cat "$outdir/e2e.txt"
cat "$outdir/machine.txt"
[[ $rc == 0 ]] || { echo "run_e2e.sh: FAIL: e2e_latency exit $rc" >&2; exit 1; }
echo "results: $outdir/e2e.txt $outdir/e2e.json $outdir/e2e_samples.csv"
