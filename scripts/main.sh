#!/usr/bin/env bash
# The main job on the built-in scenes, from a clean clone: bash scripts/main.sh
# Sweeps the reference and A* planners over every built-in scene, symbolically and in
# physics, into results/builtin.sqlite (a rerun resumes it and skips the finished rows),
# then writes the report and prints where it is.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
RESULTS=${RESULTS:-results/builtin.sqlite}
REPORT=${REPORT:-results/builtin-report}
cando eval --planner reference --planner astar --scenes builtin --seeds 1 --physics --workers 2 --out "$RESULTS"
echo
cando report "$RESULTS" --out "$REPORT"
echo
echo "open $(cd "$REPORT" && pwd)/index.html (tables: $REPORT/report.md)"
