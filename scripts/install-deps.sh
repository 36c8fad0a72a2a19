#!/usr/bin/env bash
# Installs every Debian package brdfsim needs. Idempotent: it asks apt only for what is missing,
# so a second run on a set-up machine does nothing and needs no network.
#   scripts/install-deps.sh [--slurm | --wave-picture]
# --slurm: also Slurm and munge, for the CTest label `slurm` (tests/slurm/, a one-node cluster
# started by the test itself; the packages start no daemon).
# --wave-picture: also Xvfb and ImageMagick, for scripts/wave-picture (GTKWave on a virtual
# screen, captured).
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache zlib1g-dev
  verilator iverilog yosys nextpnr-ice40 fpga-icestorm z3
  libsystemc-dev catch2 libcli11-dev nlohmann-json3-dev libstb-dev
  gnuplot-nox gtkwave python3 linux-perf time
  parallel
  libgmp-dev
  clang libclang-rt-14-dev
  libtinyobjloader-dev libembree-dev libassimp-dev assimp-testmodels
  qflow-tech-osu018 opensta
)
case "${1:-}" in
  "") ;;
  --slurm) packages+=(slurmctld slurmd slurm-client munge) ;;
  --wave-picture) packages+=(xvfb imagemagick) ;;
  *) echo "install-deps: unknown option '$1' (known: --slurm, --wave-picture)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: need root to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
