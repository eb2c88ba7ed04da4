#!/usr/bin/env bash
# Creates .venv and installs cando-sim with its test extras, once (again when pyproject.toml changes).
# Sourced by scripts/main.sh and scripts/test.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
PYTHON=${PYTHON:-python3}
# Headless rendering needs Mesa's EGL (software on a CPU) or OSMesa: Debian packages.
GL_PACKAGES="libegl1 libgl1-mesa-dri libosmesa6"
missing=$(for p in $GL_PACKAGES; do dpkg -s "$p" >/dev/null 2>&1 || echo "$p"; done)
if [ -n "$missing" ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
  else
    echo "note: install $missing (apt-get) for headless rendering" >&2
  fi
fi
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
fi
stamp=.venv/.cando-installed
installed() { .venv/bin/python -c "import importlib.metadata as m; m.version('cando-sim')" 2>/dev/null; }
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ] || ! installed; then
  .venv/bin/python -m pip install --quiet --upgrade pip
  .venv/bin/python -m pip install --quiet -e ".[test]"
  touch "$stamp"
fi
export PATH="$PWD/.venv/bin:$PATH"
# The Can-Do mirror that sits beside the checkout, unless the user points elsewhere.
if [ -z "${CANDO_DATA:-}" ] && [ -f ../shared/cando-data/data_samples/index.html ]; then
  CANDO_DATA="$(cd ../shared/cando-data && pwd)"
  export CANDO_DATA
fi
