#!/usr/bin/env bash
# The core's domain check (cmake/check_core_includes.cmake) passes on the real
# tree and fails on a copy where the safety domain includes a tracking header.
# Usage: domain_check_test.sh <source dir> <domain spec>
set -euo pipefail
src=$1 spec=$2
cmake -DCORE_DIR="$src/core" -DSPEC="$spec" -P "$src/cmake/check_core_includes.cmake"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp -r "$src/core" "$tmp/core"
printf '#pragma once\n#include "ssm/core/tracking/track_manager.hpp"\n' \
  > "$tmp/core/include/ssm/core/safety/bad_dependency.hpp"
if out=$(cmake -DCORE_DIR="$tmp/core" -DSPEC="$spec" -P "$src/cmake/check_core_includes.cmake" 2>&1); then
  echo "FAIL: the check accepted safety -> tracking"; exit 1
fi
grep -q "core/include/ssm/core/safety/bad_dependency.hpp" <<<"$out" || { echo "FAIL: error does not name the file: $out"; exit 1; }
grep -q "domain safety may use: safety;base\|domain safety may use: safety,base\|may use" <<<"$out"
echo "ok: the check names $(grep -o 'core/include/ssm/core/safety/bad_dependency.hpp' <<<"$out" | head -1)"
