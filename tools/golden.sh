#!/usr/bin/env bash
# Golden outputs of `fineplan cspace` and `fineplan uncertainty` on every
# fixture (tests/golden_test.cpp). Without arguments: check them. With
# --update: rewrite tests/data/golden/*.golden after an intended change of
# output, printing which sections changed (commit them with the reason).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target golden_test fineplan
if [ "${1:-}" = "--update" ]; then
  FINEPLAN_UPDATE_GOLDEN=1 build/release/tests/golden_test
else
  build/release/tests/golden_test
fi
