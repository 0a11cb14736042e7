#!/usr/bin/env bash
# The main job: build (release, exact arithmetic) and compute the certified
# contact-space topology of the embedded default task (examples/block_corner.yaml)
# over its orientation window — critical orientations, cells, primary states,
# G-Nom — with pictures, the uncertainty envelopes of every contact, and the
# table of the states with their nominal reaction cones (chapter 5), and the
# search for a plan (chapter 6) with its check, into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/deps.sh
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
rm -rf out/cspace out/uncertainty out/states
mkdir -p out
build/release/apps/fineplan cspace default --json out/cspace.json --svg out/cspace --dot out/gnom.dot
echo "where the goal (50, 25, 0) lies:"
build/release/apps/fineplan locate default 50 25 0
build/release/apps/fineplan uncertainty default --json out/uncertainty.json --svg out/uncertainty
build/release/apps/fineplan states default --json out/states.json --svg out/states
echo "what pushing into the corner (-1, -1, 0) can do at the goal:"
build/release/apps/fineplan outcomes default 50 25 0 -1 -1 0
build/release/apps/fineplan operators default 50 25 0 --json out/operators.json --svg out/operators.svg
# The plan and its independent check. Exit 3 (no complete plan, or an invalid
# plan) is an answer, not a failure of the job: the default task has no plan yet
# (docs/decisions/0019); the table says which nodes are blocked and why.
echo "the plan of the default task (chapter 6), and its check:"
status=0
build/release/apps/fineplan plan default --json out/plan.json --dot out/plan.dot --svg out/plan.svg ||
  status=$?
[ "$status" -eq 0 ] || [ "$status" -eq 3 ] || exit "$status"
status=0
build/release/apps/fineplan verify default out/plan.json || status=$?
[ "$status" -eq 0 ] || [ "$status" -eq 3 ] || exit "$status"
build/release/apps/fineplan view default --plan out/plan.json --html out/view.html
echo "fineplan: topology in out/cspace.json; G-Nom in out/gnom.svg; slices in out/cspace/;"
echo "          envelopes and cell regions in out/uncertainty.json; pictures in out/uncertainty/;"
echo "          states, their reaction cones, force domains and confusable pairs in out/states.json;"
echo "          their pictures (DR / DC, DGr, DG) in out/states/; the goal state's directions by"
echo "          possible outcome in out/operators.json and out/operators.svg; the plan (or why"
echo "          there is none) in out/plan.json, its graph in out/plan.dot and out/plan.svg;"
echo "          the contact space in 3-D with the plan: open out/view.html in a browser"
