#!/usr/bin/env bash
# Installs the Debian packages gengrasp needs; does nothing when all are present.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libpcl-dev libeigen3-dev libfcl-dev liburdfdom-dev libassimp-dev libopencv-dev
  libosmesa6-dev libmujoco-dev libssl-dev nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev
  xvfb xauth xdotool
  "$@"  # extra packages a make target needs (make fuzz: clang)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "gengrasp: installing missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
