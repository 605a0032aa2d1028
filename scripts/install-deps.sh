#!/usr/bin/env bash
# Installs every Debian package sinav needs. Idempotent; quiet when everything is present.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libgtest-dev libbenchmark-dev librapidcheck-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libtorch-dev libopenblas0-pthread libopenblas-pthread-dev libgloo-dev
  # The fused learner's matrix products (src/nn/gemm.cc: oneDNN's sgemm, which libtorch loads too)
  libdnnl-dev
  libcairo2-dev chromium
  clang libclang-rt-14-dev parallel
  python3 python3-dev pybind11-dev python3-numpy python3-pytest python3-torch python3-yaml
  # What Stable-Baselines3 needs besides torch (Debian has neither SB3 nor Gymnasium, README.md)
  python3-cloudpickle python3-pandas python3-matplotlib
  # A one-node Slurm cluster for the sweep recipe's test (tests/cli/slurm_test.sh)
  munge slurmctld slurmd slurm-client
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
