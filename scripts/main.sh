#!/usr/bin/env bash
# The main job on the built-in scenes, from a clean clone: bash scripts/main.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
cando scenes --source builtin
echo
cando stats --source builtin
