#!/usr/bin/env bash
# Creates .venv and installs requirements.lock and cando-sim, once (again when pyproject.toml or the lock changes).
# Sourced by scripts/main.sh and scripts/test.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
PYTHON=${PYTHON:-python3}
# Headless rendering needs Mesa's EGL (software on a CPU) or OSMesa: Debian packages.
GL_PACKAGES="libegl1 libgl1-mesa-dri libosmesa6"
# The report's HTML test takes a screenshot with headless Chromium (and a font to draw text).
BROWSER_PACKAGES="chromium fonts-dejavu-core"
missing=$(for p in $GL_PACKAGES $BROWSER_PACKAGES; do dpkg -s "$p" >/dev/null 2>&1 || echo "$p"; done)
if [ -n "$missing" ]; then
  # As root, or through sudo when it needs no password (a CI runner's usual set-up).
  if [ "$(id -u)" = 0 ]; then as_root=""; elif sudo -n true 2>/dev/null; then as_root="sudo -n"; else as_root=no; fi
  if [ "$as_root" != no ] && command -v apt-get >/dev/null; then
    $as_root apt-get update -qq
    $as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing >/dev/null
  else
    echo "note: install $missing (apt-get) for headless rendering and the report's screenshot test" >&2
  fi
fi
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -m venv .venv
fi
stamp=.venv/.cando-installed
installed() { .venv/bin/python -c "import importlib.metadata as m; m.version('cando-sim')" 2>/dev/null; }
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ] || [ requirements.lock -nt "$stamp" ] || ! installed; then
  .venv/bin/python -m pip install --quiet --upgrade pip
  # The locked, tested set (runtime, model SDKs, Ray, tests, docs: scripts/lock.sh makes it), then
  # cando-sim itself without resolving anything again.
  .venv/bin/python -m pip install --quiet -r requirements.lock
  .venv/bin/python -m pip install --quiet --no-deps -e .
  touch "$stamp"
fi
export PATH="$PWD/.venv/bin:$PATH"
# The Can-Do mirror that sits beside the checkout, unless the user points elsewhere.
if [ -z "${CANDO_DATA:-}" ] && [ -f ../shared/cando-data/data_samples/index.html ]; then
  CANDO_DATA="$(cd ../shared/cando-data && pwd)"
  export CANDO_DATA
fi
