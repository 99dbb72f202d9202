#!/usr/bin/env bash
# Installs the Debian 12 packages gazelab builds and runs with. Idempotent: packages already present are skipped,
# so re-running costs one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libmujoco-dev libqhull-dev libegl-dev libegl-mesa0 libgl-dev libgl1-mesa-dri
  libeigen3-dev libopencv-dev libopencv-contrib-dev opencv-data
  liburdfdom-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libpugixml-dev libserialport-dev
  libgtest-dev libgmock-dev libbenchmark-dev clang-format-14
  # gazelab view: a GLFW window (desktop GL), libcsv for a run's log; its tests run under Xvfb and type keys with
  # xdotool.
  libglfw3-dev libcsv-dev xvfb xauth xdotool
  # The asan preset: clang-14 with ASan, UBSan and libFuzzer (libclang-rt-14-dev holds the fuzzer's runtime).
  clang-14 libclang-rt-14-dev
  # The coverage preset's line and branch figures (gcc's gcov counters, summed by gcovr).
  gcovr
  python3 python3-numpy python3-matplotlib python3-yaml
  # The sweep tests start their own one-node Slurm cluster (munged, slurmctld, slurmd) under a temporary directory.
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
