#!/usr/bin/env bash
# Installs the build, test and plotting dependencies from Debian packages.
# Safe to run any number of times: packages already present are left alone.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  clang libclang-rt-dev  # the fuzz harnesses: Clang, libFuzzer and its sanitizer runtimes
  libeigen3-dev
  libnlopt-dev libnlopt-cxx-dev
  coinor-libipopt-dev
  nlohmann-json3-dev
  catch2
  libcli11-dev
  libbenchmark-dev
  gnuplot-nox fonts-dejavu-core
  python3
  # the Python module (scripts/install-python.sh) and its tests: pybind11, NumPy, pytest, and
  # Matplotlib and pandas for examples/quickstart.py and to_dataframe()
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib python3-pandas
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
