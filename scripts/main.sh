#!/usr/bin/env bash
# The main job on the built-in scenes, from a clean clone: bash scripts/main.sh
# Sweeps the reference and A* planners over every built-in scene, symbolically and in
# physics, into results/builtin-<commit>.sqlite (a rerun of the same commit resumes it and
# skips the finished rows; results never mix code versions), then writes the report and
# prints where it is.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
TAG=$(git rev-parse --short=12 HEAD 2>/dev/null || echo local)
RESULTS=${RESULTS:-results/builtin-$TAG.sqlite}
REPORT=${REPORT:-results/builtin-$TAG-report}
cando eval --planner reference --planner astar --scenes builtin --seeds 1 --physics --workers 2 --out "$RESULTS"
echo
cando report "$RESULTS" --out "$REPORT"
echo
echo "open $(cd "$REPORT" && pwd)/index.html (tables: $REPORT/report.md)"
