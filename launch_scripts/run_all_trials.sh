#!/usr/bin/env bash
# run_all_trials.sh [OUTDIR] [--tracker NAME] [--mode M] [--scenarios GLOB] [--no-video]
#
# The README's main command: runs the six shipped NIST trials
# (config/scenarios/nist_[sd]*.yaml: nist_static_*, nist_dynamic_*; --scenarios
# 'nist_tim_ust_*.yaml' the same six in the TiM571 + UST-10LX cell) with
# run_trial.sh, each in its own private network
# namespace, then prints one table (scenario, mode, events, failures, minimum
# distance, robot travel, time at full speed) with the paths of the reports and
# plots, and renders a video of one trial with ssm_viewer.
# OUTDIR defaults to trials/ (under the project root). --mode overrides every
# scenario's trial.mode (default: each scenario's own). Exit 1 when any trial failed.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
outdir="" tracker=legs mode="" glob="nist_[sd]*.yaml" video=1
bin=${SSM_BIN:-$root/build/bin}
while [[ $# -gt 0 ]]; do
  case $1 in
    --tracker) tracker=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --scenarios) glob=$2; shift 2 ;;
    --no-video) video=0; shift ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "run_all_trials.sh: unknown option '$1'" >&2; exit 2 ;;
    *) outdir=$1; shift ;;
  esac
done
outdir=${outdir:-$root/trials}
mkdir -p "$outdir" && outdir=$(cd "$outdir" && pwd)
cd "$root"

scenarios=(config/scenarios/$glob)
[[ -f ${scenarios[0]} ]] || { echo "run_all_trials.sh: no scenarios config/scenarios/$glob" >&2; exit 2; }
rows=()
any_fail=0
for s in "${scenarios[@]}"; do
  name=$(basename "$s" .yaml)
  dir=$outdir/$name${mode:+_$mode}${tracker:+_$tracker}
  args=("$s" "$dir" --tracker "$tracker" --bin "$bin")
  [[ -n $mode ]] && args+=(--mode "$mode")
  "$here/run_trial.sh" "${args[@]}" 2>&1 | tee "$dir.run.log" | sed "s/^/[$name] /"
  rc=${PIPESTATUS[0]}
  [[ $rc == 0 ]] || any_fail=1
  rows+=("$name|$dir|$rc")
done

# One table from the report.json files.
python3 - "$outdir" "${rows[@]}" <<'EOF'
import json, os, sys
print()
hdr = f"{'scenario':<26} {'mode':<12} {'tracker':<7} {'events':>6} {'failures':>8} {'min dist [m]':>12} {'travel [m]':>10} {'full speed [s]':>14}  result"
print(hdr)
print("-" * len(hdr))
for row in sys.argv[2:]:
    name, d, rc = row.rsplit("|", 2)
    mode = tracker = "?"
    try:
        tail = os.path.basename(d)[len(name):].lstrip("_").split("_")
        tracker = tail[-1] if tail and tail[-1] else "?"
        with open(os.path.join(d, "processes", "trial", "monitor.state")) as f:
            argv = json.load(f).get("argv", [])
        mode = argv[argv.index("--mode") + 1] if "--mode" in argv else "?"
    except (OSError, ValueError, IndexError):
        pass
    try:
        r = json.load(open(os.path.join(d, "report.json")))
        s = r["summary"]
        mins = [e["min_distance_m"] for e in r["events"] if e.get("min_distance_m") is not None]
        md = f"{min(mins):.3f}" if mins else "-"
        res = "PASS" if rc == "0" else ("FAIL" if rc == "1" else f"ERROR {rc}")
        print(f"{name:<26} {mode:<12} {tracker:<7} {s['events']:>6} {s['failures']:>8} {md:>12} "
              f"{s['robot_travel_m']:>10.2f} {s.get('time_at_full_speed_s', float('nan')):>14.2f}  {res}")
    except (OSError, ValueError, KeyError) as e:
        print(f"{name:<26} {mode:<12} {tracker:<7} {'-':>6} {'-':>8} {'-':>12} {'-':>10} {'-':>14}  "
              f"ERROR {rc} (no report: see {d}.run.log)")
print()
for row in sys.argv[2:]:
    name, d, rc = row.rsplit("|", 2)
    print(f"{name}: report {d}/report.json, plots {d}/*.png, logs {d}/processes/trial/")
EOF

if [[ $video == 1 ]]; then
  first=$(echo "${rows[0]}" | cut -d'|' -f2)
  if [[ -x $bin/ssm_viewer && -s $first/trial.lcm ]]; then
    # The viewer reads a `cell:` mapping: when the scenario names a cell file, that file.
    cell_file=$(python3 -c 'import os, sys, yaml
s = sys.argv[1]; c = yaml.safe_load(open(s)).get("cell")
print(os.path.join(os.path.dirname(s), c) if isinstance(c, str) else s)' "${scenarios[0]}")
    if "$bin/ssm_viewer" --config "$cell_file" --render "$first/trial.lcm" --out "$first/trial.mp4" \
        --fps 10 --log-level warn; then
      echo "video: $first/trial.mp4"
    else
      echo "video: ssm_viewer could not render $first/trial.lcm" >&2
    fi
  else
    echo "video: skipped (no ssm_viewer or no trial.lcm)" >&2
  fi
fi
[[ $any_fail == 0 ]] && echo "all trials passed" || echo "SOME TRIALS FAILED"
exit $any_fail
