#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs, only when some are missing.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev default-jdk-headless
  libeigen3-dev libpcl-dev libopencv-dev libyaml-cpp-dev libcli11-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev libsodium-dev libssl-dev nlohmann-json3-dev libjchart2d-java python3 python3-yaml libbz2-dev
  iproute2 util-linux procps faketime
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "Installing: ${missing[*]}"
  SUDO=""; [[ $(id -u) -eq 0 ]] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
