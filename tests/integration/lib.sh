# Helpers shared by tests/integration/test_*.sh (sourced, never run; not a
# test itself: ctest registers test_*.sh only). Usage, right after
# `set -euo pipefail`:
#   source "$(dirname "$0")/lib.sh"
#
# On source it sets
#   BIN, SRC        from SSM_BIN / SSM_SOURCE (required: the script stops
#                   with a message naming the variable when one is unset)
#   LOCAL_LCM_URL   udpm with ttl=0: multicast that stays on this host's
#                   (the namespace's) loopback; scripts that talk LCM do
#                   `export LCM_DEFAULT_URL=$LOCAL_LCM_URL`
#   pids=()         background processes that cleanup kills
#
# Functions
#   need_bins skip|fail NAME...    each $BIN/NAME must be executable; else
#                                  "SKIP: NAME not built" and exit 0 (skip) or
#                                  "FAIL: NAME not built" and exit 1 (fail)
#   need_python_yaml               "SKIP: python3-yaml missing", exit 0, unless
#                                  python3 can import yaml
#   make_work NAME                 work=$(mktemp -d /tmp/NAME.XXXXXX) and an EXIT
#                                  trap running cleanup: stop_all_bg, then
#                                  cleanup_hook (if the script defines that
#                                  function, e.g. `ssm_launch ... stop`), then
#                                  rm -rf $work (kept, and its path printed,
#                                  with KEEP=1)
#   stop_all_bg                    SIGTERM to every pid in pids, waits for them,
#                                  empties pids (a script may add its own:
#                                  `cmd & pids+=($!)`)
#   fail MESSAGE...                "FAIL: MESSAGE" and the last FAIL_TAIL (15)
#                                  lines of every $work/*.err on stderr (none
#                                  with FAIL_TAIL=0; FAIL_FILES, a glob below
#                                  $work, names other files: 'processes/*/*.log'),
#                                  exit 1
#   wait_for FILE PATTERN [S]      until grep finds PATTERN in FILE, at most S
#                                  seconds (10); fail otherwise
#   start_bg [--out] NAME CMD...   runs CMD in the background, stderr to
#                                  $work/NAME.err (with --out stdout to
#                                  $work/NAME.out as well), adds its pid to
#                                  pids and sets NAME_pid (NAME: an identifier)
#   wait_ok NAME [WHAT]            waits for NAME_pid (and drops it from pids);
#                                  fail "WHAT exited with N" (WHAT defaults to
#                                  NAME) unless it exits 0
#   stop_bg NAME...                SIGINT to each NAME_pid, then wait_ok each
#                                  (the graceful stop every process supports)
#   shorten_scenario IN OUT DURATION_S [NAME [SED_EXPR...]]
#                                  copies scenario IN to OUT with duration_s set,
#                                  name set (when NAME is not empty), the robot
#                                  model path made absolute (OUT lives in $work)
#                                  and any further sed expressions applied;
#                                  fail when duration_s did not change
#   scenario_number FILE KEY       the first number of `KEY:` in FILE
#                                  (e.g. reaction_s, decel_m_s2)
: "${SSM_BIN:?set SSM_BIN to build/bin}" "${SSM_SOURCE:?set SSM_SOURCE to the source root}"
BIN=$SSM_BIN
SRC=$SSM_SOURCE
LOCAL_LCM_URL='udpm://239.255.76.67:7667?ttl=0'
pids=()
work=""

need_bins() {
  local mode=$1 b
  shift
  for b in "$@"; do
    [[ -x $BIN/$b ]] && continue
    if [[ $mode == skip ]]; then echo "SKIP: $b not built"; exit 0; fi
    echo "FAIL: $b not built" >&2
    exit 1
  done
}

need_python_yaml() {
  python3 -c 'import yaml' 2>/dev/null || { echo "SKIP: python3-yaml missing"; exit 0; }
}

stop_all_bg() {
  local p
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  pids=()
}

cleanup() {
  stop_all_bg
  if declare -F cleanup_hook >/dev/null; then cleanup_hook || true; fi
  [[ -n $work ]] || return 0
  if [[ "${KEEP:-0}" == 1 ]]; then echo "files kept in $work"; else rm -rf "$work"; fi
}

make_work() {
  work=$(mktemp -d "/tmp/$1.XXXXXX")
  trap cleanup EXIT
}

fail() {
  echo "FAIL: $*" >&2
  local f
  if [[ -n $work && ${FAIL_TAIL:-15} != 0 ]]; then
    for f in "$work"/${FAIL_FILES:-*.err}; do
      [[ -f $f ]] || continue
      echo "--- $f" >&2
      tail -n "${FAIL_TAIL:-15}" "$f" >&2
    done
  fi
  exit 1
}

wait_for() {
  local n=$(( ${3:-10} * 20 ))
  for _ in $(seq "$n"); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    sleep 0.05
  done
  fail "'$2' did not appear in $1"
}

start_bg() {
  local out=0
  if [[ $1 == --out ]]; then out=1; shift; fi
  local name=$1
  shift
  if [[ $out == 1 ]]; then
    "$@" >"$work/$name.out" 2>"$work/$name.err" &
  else
    "$@" 2>"$work/$name.err" &
  fi
  pids+=("$!")
  printf -v "${name}_pid" '%s' "$!"
}

wait_ok() {
  local var="${1}_pid" rc=0 p kept=()
  wait "${!var}" || rc=$?
  # Reaped: cleanup must not signal that pid again (it could be reused).
  for p in "${pids[@]}"; do [[ $p == "${!var}" ]] || kept+=("$p"); done
  pids=("${kept[@]}")
  [[ $rc == 0 ]] || fail "${2:-$1} exited with $rc"
}

stop_bg() {
  local name var
  for name in "$@"; do
    var="${name}_pid"
    kill -INT "${!var}" 2>/dev/null || true
  done
  for name in "$@"; do wait_ok "$name"; done
}

shorten_scenario() {
  local in=$1 out=$2 duration_s=$3 name=${4:-}
  local args=(-e "s/^duration_s: .*/duration_s: $duration_s/"
              -e "s|model: ../robots/rail7.yaml|model: $SRC/config/robots/rail7.yaml|")
  if [[ -n $name ]]; then args+=(-e "s/^name: .*/name: $name/"); fi
  local e
  for e in "${@:5}"; do args+=(-e "$e"); done
  sed "${args[@]}" "$in" >"$out"
  grep -q "^duration_s: $duration_s\$" "$out" || fail "could not shorten the scenario $in"
}

scenario_number() { sed -n "s/^ *$2: *\([0-9.]*\).*/\1/p" "$1" | head -n 1; }
