#!/usr/bin/env bash
# clang-format on every source (no changes allowed) and clang-tidy on the
# translation units that do not instantiate CGAL (those are checked by the
# compiler's warnings; clang-tidy on them costs minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t sources < <(git ls-files '*.cpp' '*.h')
clang-format --dry-run --Werror "${sources[@]}"
echo "clang-format: ${#sources[@]} files clean"
if [ -f build/release/compile_commands.json ]; then
  mapfile -t tidy < <(git ls-files 'kernel/*.cpp' 'cspace/*.cpp' 'uncertainty/*.cpp' 'states/*.cpp' 'planner/*.cpp' 'io/*.cpp' 'apps/*.cpp' |
    grep -v -e algebraic.cpp -e convex_pieces.cpp -e cell_region.cpp)
  # Two at a time (the machine has two cores); each unit's messages stay together.
  printf '%s\n' "${tidy[@]}" | xargs -P 2 -n 1 clang-tidy --quiet -p build/release 2>/dev/null |
    tee /tmp/fineplan-tidy.log | grep -E 'warning:|error:' | head -50 || true
  if grep -q 'error:' /tmp/fineplan-tidy.log; then echo "clang-tidy: errors"; exit 1; fi
  echo "clang-tidy: ${#tidy[@]} translation units checked"
fi
