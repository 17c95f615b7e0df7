#!/usr/bin/env bash
# Every test: the Rust workspace (cargo test), then the Python package (crates/py, built with
# maturin into a virtual environment under the target directory) and its pytest suite.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo test --workspace"
cargo test --workspace

# The Python tests replay the CLI's learning.csv: build the CLI (dev profile, as cargo test).
cargo build -p entrobot-cli
target_dir="${CARGO_TARGET_DIR:-$PWD/target}"
export ENTROBOT_BIN="$target_dir/debug/entrobot"

echo "== Python package"
venv="$target_dir/py-venv"
python="${PYTHON:-python3}"
if [ ! -x "$venv/bin/python" ]; then
  "$python" -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet --upgrade pip
"$venv/bin/python" -m pip install --quiet "maturin>=1.7,<2" "gymnasium>=1.0" numpy pytest
"$venv/bin/python" -m pip install --quiet --force-reinstall --no-deps .

echo "== pytest tests/python"
set +e
(cd tests/python && "$venv/bin/python" -m pytest -q -p no:cacheprovider .)
status=$?
set -e
if [ "$status" -eq 5 ]; then
  echo "error: pytest collected no tests" >&2
  exit 1
fi
exit "$status"
