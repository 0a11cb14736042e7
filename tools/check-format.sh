#!/usr/bin/env bash
# clang-format on every source (no changes allowed) and clang-tidy on the
# translation units that do not instantiate CGAL (those are checked by the
# compiler's warnings; clang-tidy on them costs minutes). clang-tidy skips the
# units it passed before unchanged (tools/tidy-cached.py).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t sources < <(git ls-files '*.cpp' '*.h')
clang-format --dry-run --Werror "${sources[@]}"
echo "clang-format: ${#sources[@]} files clean"
if [ -f build/release/compile_commands.json ]; then
  mapfile -t tidy < <(git ls-files 'kernel/*.cpp' 'cspace/*.cpp' 'uncertainty/*.cpp' 'states/*.cpp' 'planner/*.cpp' 'io/*.cpp' 'apps/*.cpp' |
    grep -v -e algebraic.cpp -e convex_pieces.cpp -e cell_region.cpp)
  # Two at a time; a unit whose preprocessed text, flags and configuration
  # passed before is not checked again (tools/tidy-cached.py).
  python3 tools/tidy-cached.py build/release "${tidy[@]}"
fi
