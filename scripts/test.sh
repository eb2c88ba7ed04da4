#!/usr/bin/env bash
# The whole test suite, from a clean clone: bash scripts/test.sh [pytest args]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
python -m ruff check .
python -m ruff format --check .
python -m pytest "$@"
