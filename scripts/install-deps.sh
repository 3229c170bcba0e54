#!/usr/bin/env bash
# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Installs the Debian 12 packages ARC Nav needs. Idempotent: does nothing when all are present.
set -euo pipefail
PACKAGES=(
    build-essential cmake ninja-build pkg-config
    libompl-dev ompl-demos libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev
    liboctomap-dev libdynamicedt3d-dev octomap-tools
    libfcl-dev libccd-dev libassimp-dev
    libeigen3-dev libsuitesparse-dev
    libcli11-dev libyaml-cpp-dev libspdlog-dev
    libcairo2-dev libpng-dev zlib1g-dev libbz2-dev python3-matplotlib
    libgtest-dev libgmock-dev libbenchmark-dev
    parallel
)
missing=()
for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi
echo "Installing: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
