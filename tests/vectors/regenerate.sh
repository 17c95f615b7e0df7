#!/usr/bin/env bash
# Recompute tests/vectors from the peer libraries (see README.md beside this script).
#
#   bash tests/vectors/regenerate.sh            # compare: exit 1 when a value differs
#   bash tests/vectors/regenerate.sh --write    # rewrite the files with the new values
#
# Installs the pinned versions the files were made with into a virtual environment under the
# target directory (needs Python >= 3.11 and PyPI), then runs regenerate.py. JIDT and ndd
# values are kept as recorded (regenerate.py says why).
set -euo pipefail
cd "$(dirname "$0")/../.."
venv="${CARGO_TARGET_DIR:-$PWD/target}/vectors-venv"
if [ ! -x "$venv/bin/python" ]; then
  "${PYTHON:-python3}" -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --upgrade pip
"$venv/bin/python" -m pip install --quiet "numpy==2.4.*" "scipy==1.17.*" "pyinform==0.2.0" \
  "dit==2.3.*" "infomeasure==0.6.3"
status=0
"$venv/bin/python" tests/vectors/regenerate.py "$@" || status=$?
"$venv/bin/python" tests/vectors/regenerate_multivariable.py "$@" || status=$?
exit "$status"
