#!/usr/bin/env bash
# The leg classifier the benchmark rows with LEG_MODEL use: ssm_train_legs on
# the public leg_tracker repository's training scans (github.com/angusleigh/
# leg_tracker, BSD-3-Clause, rosbags/training_scans_res=0.33/; not part of
# this repository): every positive bag there (people walking in a cleared
# area, their leg clusters annotated) and every scanner of the one negative
# bag (rooms without people), all negatives kept. None of the benchmark's
# annotated bags is used for training.
#
#   tools/leg_benchmark/train_leg_model.sh TRAINDIR MODEL.yaml
#
# TRAINDIR holds positive_{1,2,3,4,6,7}_extracted.bag and negative_2.bag.
# Environment: SSM_BIN (default build/bin). Exit 0 done, 2 otherwise.
set -euo pipefail
[[ $# -eq 2 ]] || { echo "usage: $0 TRAINDIR MODEL.yaml" >&2; exit 2; }
dir=$1
out=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin=${SSM_BIN:-$here/../../build/bin}
[[ -x $bin/ssm_train_legs ]] || { echo "$0: $bin/ssm_train_legs: not built (set SSM_BIN)" >&2; exit 2; }
args=()
for i in 1 2 3 4 6 7; do
  bag=$dir/positive_${i}_extracted.bag
  [[ -f $bag ]] || { echo "$0: $bag: missing" >&2; exit 2; }
  args+=(--pos "$bag" /training_scan)
done
[[ -f $dir/negative_2.bag ]] || { echo "$0: $dir/negative_2.bag: missing" >&2; exit 2; }
for topic in /left_scan /right_scan /rear_scan; do args+=(--neg "$dir/negative_2.bag" "$topic"); done
exec "$bin/ssm_train_legs" "${args[@]}" --undersample-negative 1 -o "$out"
