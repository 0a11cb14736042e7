#!/usr/bin/env bash
# Installs what fineplan needs from Debian 12's packages, only what is missing.
set -euo pipefail
packages=(
  build-essential cmake ninja-build ccache pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libboost-graph-dev libeigen3-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  graphviz librsvg2-bin
  pybind11-dev python3-dev python3-pytest
  libjs-three
)
# chromium: the viewer's test loads its pages in headless Chromium.
if [ "${1:-}" = "--dev" ]; then packages+=(clang-format clang-tidy valgrind chromium); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fineplan: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
