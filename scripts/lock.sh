#!/usr/bin/env bash
# Re-locks the tested dependency set: bash scripts/lock.sh [uv pip compile args, e.g. --upgrade-package mujoco]
# requirements.lock pins every package (the runtime, the model SDKs, Ray, the tests and the docs) for every
# platform, for Python 3.11.5 and later; scripts/setup.sh installs it with `pip install -r`, then cando-sim
# itself with --no-deps. pyproject.toml keeps the ranges; this file is what CI and the README's commands install.
# uv keeps the versions already in requirements.lock unless told to move one (--upgrade, --upgrade-package).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
if ! command -v uv >/dev/null; then
  echo "scripts/lock.sh needs uv: pip install uv" >&2
  exit 2
fi
uv pip compile pyproject.toml --extra test --universal --python-version 3.11.5 --quiet \
  --custom-compile-command "bash scripts/lock.sh" -o requirements.lock "$@"
