#!/usr/bin/env bash
# Installs the Debian packages hlpm builds and runs with. Does nothing when all are present.
# Each package and what it is for is listed in README.md ("Dependencies").
set -euo pipefail

packages=(
  build-essential cmake pkg-config   # compiler and build
  python3                            # the tables and figure picking of make reproduce
  libeigen3-dev                      # small vectors and least-squares fits
  libtomlplusplus-dev                # scene files (TOML)
  libcli11-dev                       # the command line
  nlohmann-json3-dev                 # summary.json and report.json
  catch2                             # tests (v2)
  libpng-dev                         # PNG: writing frames, reading them for hlpm compare
  libhdf5-dev hdf5-tools             # snapshots and checkpoints; h5dump checks them
  libxdmf-dev libxml2-dev libboost-dev  # the tests read snapshots.xdmf with the XDMF reference library
  python3-h5py                       # the tests check snapshots.h5 and the XDMF with h5py, independently of hlpm
  python3-paraview                   # pvpython: the tests open snapshots.xdmf with ParaView's own readers; users view runs in ParaView
  ffmpeg                             # optional --video assembly
  parallel                           # GNU parallel: hlpm sweep job lists on one or many hosts (tests)
  gnuplot-nox                        # figures of make reproduce, plots of hlpm study
  libbenchmark-dev                   # make bench: Google Benchmark for the micro benchmarks
  clang libclang-rt-14-dev libomp-14-dev  # make fuzz: libFuzzer and OpenMP for clang
)

missing=()
for p in "${packages[@]}"; do
  # dpkg-query prints "install ok installed" only for a fully installed package.
  if [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "hlpm: missing Debian packages: ${missing[*]}" >&2
  echo "hlpm: run as root:  apt-get update && apt-get install -y ${missing[*]}" >&2
  exit 1
fi

echo "hlpm: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
