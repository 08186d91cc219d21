#!/usr/bin/env bash
# Configures and builds into build/ (executables in build/bin/).
# Usage: scripts/build.sh [extra cmake args...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/install_deps.sh
# Key files must be owner-only or every process refuses them; git records no
# such permission, so a fresh checkout gets them here.
chmod 600 config/keys/*.key
gen=(); command -v ninja >/dev/null && gen=(-G Ninja)
[[ -f build/CMakeCache.txt ]] && gen=()
cmake -S . -B build "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
cmake --build build -j"$(nproc)"
