#!/usr/bin/env bash
# Real-time factor of ssm_retrack on a recorded log: N runs per implementation
# and occlusion rate; prints median and best of the wall-clock speed and of the
# speed by the main thread's CPU time (the machine is shared: wall time varies).
#   tools/ssm_retrack/measure_real_log.sh LOG BACKGROUND [N] [extra ssm_retrack flags]
# BACKGROUND "-": recorded from the log's first scans (no background file).
set -euo pipefail
log=$1 bg=$2 n=${3:-7}
shift $(( $# >= 3 ? 3 : 2 ))
bin=${SSM_BIN:-build/bin}
src=${SSM_SOURCE:-.}
bgflag=(--background "$bg")
[[ $bg == - ]] && bgflag=()
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "# $(date -u +%FT%TZ) $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); $log, background $bg, $n runs $*"
printf '%-5s %-10s %10s %10s %10s %10s\n' impl occlusion wall_med wall_best cpu_med cpu_best
for impl in legs pcl; do
  for occ in 0 10 1; do
    walls=() cpus=()
    for ((i = 0; i < n; ++i)); do
      out=$("$bin/ssm_retrack" "$log" -o "$tmp/o$i.lcm" --config "$src/config/tracker/nist.yaml" \
            "${bgflag[@]}" --impl "$impl" --occlusion-every "$occ" -q "$@" 2>&1)
      rm -f "$tmp/o$i.lcm"
      walls+=("$(sed -n 's/.*s: \([0-9]*\)x real time$/\1/p' <<<"$out")")
      cpus+=("$(sed -n 's/.*tracking (\([0-9]*\)x real time).*/\1/p' <<<"$out")")
    done
    med() { printf '%s\n' "$@" | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
    best() { printf '%s\n' "$@" | sort -n | tail -1; }
    printf '%-5s %-10s %9sx %9sx %9sx %9sx\n' "$impl" "$( ((occ == 0)) && echo off || echo "every $occ")" "$(med "${walls[@]}")" "$(best "${walls[@]}")" \
      "$(med "${cpus[@]}")" "$(best "${cpus[@]}")"
  done
done
