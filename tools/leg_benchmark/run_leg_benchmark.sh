#!/usr/bin/env bash
# The public leg_tracker benchmark (angusleigh/leg_tracker_benchmarks, Leigh
# et al., ICRA 2015) through this project's tracker: every bag of BAGDIR
# (NAME.bag or NAME.bag.zip) is imported (ssm_import), re-tracked with each
# implementation and each background mode (ssm_retrack --background none, and
# online: a static map learned while tracking, with the base's odometry
# compensated where the bag has it) and scored against its
# annotations (track_compare, the benchmark's 0.75 m gate), and a table is
# printed and written to OUTDIR/results.md. README.md says how the scoring
# compares with the published one.
#
#   tools/leg_benchmark/run_leg_benchmark.sh BAGDIR OUTDIR
#
# Environment: SSM_BIN (the tools, default build/bin), IMPLS (default "legs
# pcl"), BACKGROUNDS (default "none online"), GATE_M (default 0.75),
# EGO_MOTION (default "odom": the online rows compensate the bag's odometry
# where it has one; "scan": the online rows compensate the motion estimated
# from the scans, ssm_retrack --ego-motion scan, on every bag, odometry or
# not), RETRACK_ARGS (more ssm_retrack options, e.g. the scan odometry's
# tuning), LEG_MODEL (a trained leg classifier, tools/ssm_train_legs, used by
# every row; LEG_MIN_P, LEG_SHIELD_P and LEG_SURE_FRAMES its settings, default
# 0.3, 0.8 and 3; train_leg_model.sh makes the model). OUTDIR must not exist or be empty (nothing is overwritten).
# Exit 0 done, 2 unusable arguments or a step failed.
set -euo pipefail

usage() { echo "usage: $0 BAGDIR OUTDIR" >&2; exit 2; }
[[ $# -eq 2 ]] || usage
bagdir=$1
outdir=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
bin=${SSM_BIN:-$root/build/bin}
impls=${IMPLS:-legs pcl}
backgrounds=${BACKGROUNDS:-none online}
gate=${GATE_M:-0.75}
ego=${EGO_MOTION:-odom}
read -r -a extra_args <<<"${RETRACK_ARGS:-}"
leg_model=${LEG_MODEL:-}
if [[ -n $leg_model ]]; then
  [[ -f $leg_model ]] || { echo "$0: LEG_MODEL=$leg_model: no such file" >&2; exit 2; }
  leg_model=$(cd "$(dirname "$leg_model")" && pwd)/$(basename "$leg_model")
fi
[[ $ego == odom || $ego == scan ]] || { echo "$0: EGO_MOTION=$ego: odom or scan" >&2; exit 2; }

[[ -d $bagdir ]] || { echo "$0: $bagdir: not a directory" >&2; exit 2; }
if [[ -e $outdir && -n $(ls -A "$outdir") ]]; then
  echo "$0: $outdir: exists and is not empty (nothing is overwritten)" >&2
  exit 2
fi
for t in ssm_import ssm_retrack track_compare; do
  [[ -x $bin/$t ]] || { echo "$0: $bin/$t: not built (set SSM_BIN)" >&2; exit 2; }
done
shopt -s nullglob
names=()
for f in "$bagdir"/*.bag.zip "$bagdir"/*.bag; do
  n=$(basename "$f"); n=${n%.zip}; n=${n%.bag}
  [[ " ${names[*]-} " == *" $n "* ]] || names+=("$n")
done
[[ ${#names[@]} -gt 0 ]] || { echo "$0: no *.bag or *.bag.zip in $bagdir" >&2; exit 2; }
mkdir -p "$outdir/bags"
outdir=$(cd "$outdir" && pwd)

# Per bag: LaserScan topic, scanner id, cell, the cell frame's pose on the
# base (x y yaw_deg: the laser's mount on base_link from the bag's /tf, as
# ssm_import --poses-csv reports it; "-" when the bag has no odometry), the
# annotation sector (the benchmark's clear_mot launch files; none = the whole
# field of view).
settings() {
  case $1 in
    general_tracking_moving_*|general_tracking_stationary_*)
      echo "/scan scan $here/moving_cell.yaml 0.850,0.235,42.1 -80 12" ;;
    person_following_outdoor_*)
      echo "/scan_base2 scan_base2 $here/outdoor_cell.yaml -" ;;
    *) return 1 ;;
  esac
}

# A tracker configuration: config/tracker/nist.yaml (the tuning on this
# checkout) with the bag's cell, its one scanner's sender and absolute key
# paths, and the tuning for these bags in static_map.yaml here: the static
# map's (a single echo is static, looked up 0.3 m around; docs/real_data.md,
# run 4), the legs' shape test (straight edges are no legs; run 6) and the
# tracks' times for 7.5-10 Hz scans (run 7).
make_config() {   # ID CELL OUT
  python3 - "$root/config/tracker/nist.yaml" "$1" "$2" "$3" "$leg_model" "${LEG_MIN_P:-0.3}" "${LEG_SHIELD_P:-0.8}" "${LEG_SURE_FRAMES:-3}" <<'EOF'
import os, sys, yaml
src, sid, cell, out, model, min_p, shield_p, sure_frames = sys.argv[1:]
cfg = yaml.safe_load(open(src))
base = os.path.dirname(os.path.abspath(src))
absolute = lambda p: p if os.path.isabs(p) else os.path.normpath(os.path.join(base, p))
cfg["cell"] = cell
cfg["scans"]["senders"] = {sid: "scanner_" + sid}
cfg["scans"]["key_files"] = [absolute(k) for k in cfg["scans"]["key_files"]]
if "signing" in cfg and "key_file" in cfg["signing"]:
    cfg["signing"]["key_file"] = absolute(cfg["signing"]["key_file"])
tuning = yaml.safe_load(open(os.path.join(os.path.dirname(os.path.abspath(cell)), "static_map.yaml")))
cfg["static_map"] = {**cfg.get("static_map", {}), **tuning["static_map"]}
cfg["pipeline"]["legs"] = {**cfg["pipeline"].get("legs", {}), **tuning.get("legs", {})}
cfg["pipeline"]["tracks"] = {**cfg["pipeline"].get("tracks", {}), **tuning.get("tracks", {})}
if model:
    cfg["pipeline"]["legs"]["classifier"] = {"model": model, "min_leg_probability": float(min_p),
                                             "shield_leg_probability": float(shield_p),
                                             "person_sure_frames": int(sure_frames)}
with open(out, "w") as f:
    f.write("# Generated by tools/leg_benchmark/run_leg_benchmark.sh from %s\n" % src)
    yaml.safe_dump(cfg, f, sort_keys=False)
EOF
}


results=()
for n in "${names[@]}"; do
  if ! s=$(settings "$n"); then
    echo "== $n: skipped (no cell for its scanner here)" >&2
    continue
  fi
  read -r topic sid cell mount smin smax <<<"$s"
  bag=$bagdir/$n.bag
  if [[ ! -f $bag ]]; then
    if head -c 40 "$bagdir/$n.bag.zip" | grep -q "git-lfs"; then
      echo "== $n: skipped ($n.bag.zip is a Git LFS pointer, not the data)" >&2
      continue
    fi
    unzip -q -o "$bagdir/$n.bag.zip" -d "$outdir/bags"
    bag=$outdir/bags/$n.bag
  fi
  echo "== $n" >&2
  import=(rosbag "$bag" -o "$outdir/$n.lcm" --topic "$topic" --id "$sid" --truth-per-scan -q)
  [[ -n ${smin-} ]] && import+=(--truth-sector "$smin" "$smax")
  "$bin/ssm_import" "${import[@]}" 2> "$outdir/$n.import.txt" || { cat "$outdir/$n.import.txt" >&2; exit 2; }
  make_config "$sid" "$cell" "$outdir/$n.tracker.yaml"
  for impl in $impls; do
  for bgmode in $backgrounds; do
    out=$outdir/$n.$impl.$bgmode
    retrack=(--background "$bgmode")
    # The base's odometry compensated in the online mode (the cell is the
    # laser's frame: its mount on the base); `none` rows stay as before.
    # With EGO_MOTION=scan the online rows take the motion from the scans
    # instead (the cell on the base at the mount, or the laser's frame).
    label=$bgmode
    if [[ $bgmode == online && $ego == scan ]]; then
      retrack+=(--ego-motion scan)
      [[ $mount != - ]] && retrack+=(--cell-on-base ${mount//,/ })
      label="online, scan odometry"
    elif [[ $bgmode == online && $mount != - ]]; then
      retrack+=(--cell-on-base ${mount//,/ })
    else
      retrack+=(--no-ego-motion)
    fi
    "$bin/ssm_retrack" "$outdir/$n.lcm" -o "$out.lcm" --config "$outdir/$n.tracker.yaml" --impl "$impl" \
      "${retrack[@]}" ${extra_args[@]+"${extra_args[@]}"} --occlusion-every 0 --zero-processing-time -q 2> "$out.retrack.txt" ||
      { cat "$out.retrack.txt" >&2; exit 2; }
    # Every scan has its truth sample at its own utime (--truth-per-scan): a
    # 10 ms gap scores exactly the scans' track lists, as the benchmark does.
    # Tracks outside the annotated sector are not scored, as the benchmark's
    # clear_mot drops them (truth too; the import already dropped that).
    sector=()
    [[ -n ${smin-} ]] && sector=(--sector "$smin" "$smax")
    "$bin/track_compare" "$out.lcm" --truth GROUND_TRUTH --tracks TRACKS --gate-m "$gate" \
      --max-truth-gap-s 0.01 ${sector[@]+"${sector[@]}"} --json "$out.json" > "$out.compare.txt" 2>&1 ||
      { cat "$out.compare.txt" >&2; exit 2; }
    results+=("$n|$impl|$label|$out.json")
  done
  done
done
[[ ${#results[@]} -gt 0 ]] || { echo "$0: no bag could be run" >&2; exit 2; }

classifier=none
[[ -n $leg_model ]] && classifier="$leg_model (min_leg_probability ${LEG_MIN_P:-0.3}, shield_leg_probability ${LEG_SHIELD_P:-0.8}, person_sure_frames ${LEG_SURE_FRAMES:-3})"
python3 - "$gate" "$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)" "$classifier" "${results[@]}" \
  > "$outdir/results.md" <<'EOF'
import json, sys
gate, commit, classifier, rows = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
def f(v, p):
    return "n/a" if v is None else ("%.*f" % (p, v))
print("Commit %s, gate %s m (track_compare; truth per scan), leg classifier: %s\n" % (commit, gate, classifier))
# "FP ignored": 1 - (misses + ID switches) / truth objects, the score of the
# benchmark's person-following bags, where only the followed person is
# annotated and false positives are not counted.
print("| bag | tracker | background | frames | truth objects | MOTA | MOTA, FP ignored | MOTP (m) | IDF1 | FP | misses | ID switches |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    bag, impl, bgmode, path = r.split("|", 3)
    ch = json.load(open(path))["channels"]["TRACKS"]
    n = ch["truth_objects"]
    fp_ignored = 1.0 - (ch["misses"] + ch["id_switches"]) / n if n else None
    print("| %s | %s | %s | %d | %d | %s | %s | %s | %s | %d | %d | %d |" % (
        bag, impl, bgmode, ch["frames"], n, f(ch["mota"], 3), f(fp_ignored, 3), f(ch["motp_m"], 3), f(ch["idf1"], 3),
        ch["false_positives"], ch["misses"], ch["id_switches"]))
EOF
cat "$outdir/results.md"
