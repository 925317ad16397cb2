#!/usr/bin/env bash
# Idempotent setup used by every Makefile target: the Debian engines, then the virtual environment.
# Fast when nothing is missing: a few `command -v` checks and one hash comparison.
# --browser: also headless Chromium, which the tests open the report in (make test).
set -euo pipefail
cd "$(dirname "$0")/.."

missing=()
command -v yade >/dev/null 2>&1 || missing+=(yade)
command -v liggghts >/dev/null 2>&1 || missing+=(liggghts)
command -v mpirun >/dev/null 2>&1 || missing+=(liggghts)
if [ "${1:-}" = "--browser" ]; then
  command -v chromium >/dev/null 2>&1 || missing+=(chromium)
fi

apt_install() {
  if [ "$(id -u)" -eq 0 ]; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@"
  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    sudo apt-get update -qq && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@"
  else
    echo "setup: cannot install Debian packages ($*): not root and no password-less sudo." >&2
    echo "setup: install them yourself: sudo apt-get install $*" >&2
    return 1
  fi
}

if [ ${#missing[@]} -gt 0 ]; then
  packages=$(printf '%s\n' "${missing[@]}" | sort -u | tr '\n' ' ')
  echo "setup: installing Debian packages: ${packages}(about 3 minutes on a fresh machine)"
  # shellcheck disable=SC2086  # one word per package
  apt_install $packages
fi

PYTHON=${PYTHON:-python3}
lock_hash=$(sha256sum requirements.lock | cut -d' ' -f1)
if [ ! -x .venv/bin/python ] || [ "$(cat .venv/.lock-sha256 2>/dev/null)" != "$lock_hash" ]; then
  echo "setup: creating .venv from requirements.lock"
  rm -rf .venv
  if ! "$PYTHON" -m venv .venv 2>/dev/null; then
    # Debian's python3 ships without ensurepip until python3-venv is installed.
    rm -rf .venv
    apt_install python3-venv
    "$PYTHON" -m venv .venv
  fi
  # Some machines list local package folders that do not exist; pip warns once per package.
  .venv/bin/pip install -q --disable-pip-version-check -r requirements.lock \
    2> >(grep -v "^WARNING: Location 'file:" >&2)
  echo "$lock_hash" > .venv/.lock-sha256
fi

# The project itself, in editable mode: every job and test imports the work tree's packages.
project_hash=$(sha256sum pyproject.toml | cut -d' ' -f1)
if [ "$(cat .venv/.project-sha256 2>/dev/null)" != "$project_hash" ]; then
  echo "setup: installing the project into .venv (editable)"
  .venv/bin/pip install -q --disable-pip-version-check --no-deps -e . \
    2> >(grep -v "^WARNING: Location 'file:" >&2)
  echo "$project_hash" > .venv/.project-sha256
fi
