#!/usr/bin/env bash
# Installs the Debian 12 packages the package needs to build, test and run (as root).
set -euo pipefail
packages=(cmake g++ make libcgal-dev libcgal-demo libeigen3-dev libtbb-dev libboost-graph-dev
          libgmp-dev libmpfr-dev libgtest-dev ccache
          f3d xvfb xauth # f3d under xvfb-run draws the pictures (symaxis render, --png)
          doxygen     # the reference manual (target doc) and its warning test
          gnuplot-nox # the benchmark drivers' error-curve plots
          python3 python3-numpy  # the test that reads the CLI's map files as a user would
          python3-jsonschema     # the test that validates the CLI's JSON files against their schemas
          pybind11-dev python3-pybind11 python3-pytest  # the Python module symaxis and its tests
          python3-matplotlib     # the Python example map_and_plot.py
          clang-14 libfuzzer-14-dev  # the fuzz targets (scripts/run_fuzz.sh)
          parallel   # GNU parallel: the test that runs the jobs of symaxis batch --emit-jobs
          slurmctld slurmd slurm-client munge)  # a one-node Slurm: the test of scripts/slurm
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
