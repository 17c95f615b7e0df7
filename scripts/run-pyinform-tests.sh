#!/usr/bin/env bash
# PyInform's own test files against entrobot.compat.pyinform, with only the import prefix
# changed (`from pyinform…` → `from entrobot.compat.pyinform…`, `import pyinform…` likewise).
#
#   bash scripts/run-pyinform-tests.sh PATH_TO_PYINFORM_CHECKOUT
#
# Fetches nothing: give it a checkout of https://github.com/ELIFE-ASU/PyInform (master,
# v0.2.0-2-g832d8f2). Runs with $PYTHON (default: the test script's virtual environment if it
# exists, else python3), which must have entrobot installed (`pip install .`) and pytest.
set -euo pipefail

if [ $# -ne 1 ] || [ ! -d "$1/test" ]; then
  echo "usage: $0 PATH_TO_PYINFORM_CHECKOUT (a directory with PyInform's test/*.py)" >&2
  exit 2
fi
checkout="$1"
venv="${CARGO_TARGET_DIR:-$(cd "$(dirname "$0")/.." && pwd)/target}/py-venv"
if [ -z "${PYTHON:-}" ]; then
  if [ -x "$venv/bin/python" ]; then PYTHON="$venv/bin/python"; else PYTHON=python3; fi
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir "$work/test"
cp "$checkout"/test/*.py "$work/test/"
# Only the import prefix changes; the test bodies are PyInform's, byte for byte.
sed -i -E \
  -e 's/^(\s*)from pyinform(\.| )/\1from entrobot.compat.pyinform\2/' \
  -e 's/^(\s*)import pyinform(\.|\s|$)/\1import entrobot.compat.pyinform\2/' \
  "$work"/test/*.py
if grep -nE '^\s*(from|import) pyinform' "$work"/test/*.py; then
  echo "error: an import of pyinform was left unchanged" >&2
  exit 1
fi
cd "$work"
exec "$PYTHON" -m pytest -q -p no:cacheprovider test
