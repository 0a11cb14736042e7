#!/usr/bin/env bash
# Every test: the release build's suites, then the same suites under
# AddressSanitizer and UndefinedBehaviorSanitizer, then the format check.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/deps.sh --dev
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
ctest --preset release -j"$(nproc)"
cmake --preset debug >/dev/null
cmake --build --preset debug -j"$(nproc)"
ctest --preset debug -j"$(nproc)"
tools/check-format.sh
