#!/usr/bin/env bash
# The layering of fineplan (DESIGN §1, docs/decisions/0012):
#   backend <- kernel <- cspace <- uncertainty <- states <- planner <- io <- apps
# 1. every file includes project headers only from its own folder or folders
#    to its left (tests/, bench/, fuzz/ may include anything);
# 2. backend/ (the third-party arithmetic the filters need inline: CGAL's
#    intervals) includes no fineplan folder, and only .cpp files include it;
# 3. no domain header (kernel/, cspace/, uncertainty/, states/, planner/)
#    includes nlohmann, yaml-cpp, CGAL, Boost.Graph or Eigen: third-party
#    types stay in .cpp files and behind backend/.
set -euo pipefail
cd "$(dirname "$0")/.."
layers=(backend kernel cspace uncertainty states planner io apps)
declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done
fail=0
checked=0
while IFS= read -r file; do
  top=${file%%/*}
  [ -n "${rank[$top]+x}" ] || continue
  checked=$((checked + 1))
  while IFS= read -r line; do
    inc=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]*)".*/\1/' <<<"${line#*:}")
    dep=${inc%%/*}
    [ -n "${rank[$dep]+x}" ] || continue
    if [ "${rank[$dep]}" -gt "${rank[$top]}" ]; then
      echo "layering: $file:${line%%:*} includes $inc ($dep is to the right of $top)"
      fail=1
    fi
    if [[ $dep == backend && $file == *.h && $top != backend ]]; then
      echo "layering: $file:${line%%:*} (a header) includes $inc: backend/ is for .cpp files only"
      fail=1
    fi
  done < <(grep -n -E '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$file" || true)
  case $top in kernel | cspace | uncertainty | states | planner) ;; *) continue ;; esac
  [[ $file == *.h ]] || continue
  if grep -n -E '^[[:space:]]*#[[:space:]]*include[[:space:]]*<(nlohmann|yaml-cpp|CGAL|boost/graph|Eigen)' \
    "$file"; then
    echo "layering: $file (a domain header) includes a third-party header above; move it behind the .cpp"
    fail=1
  fi
done < <(git ls-files '*.h' '*.cpp' '*.hpp')
if [ "$fail" -ne 0 ]; then exit 1; fi
echo "layering: $checked files follow backend <- kernel <- cspace <- uncertainty <- states <- planner <- io <- apps"
