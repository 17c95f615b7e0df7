#!/usr/bin/env bash
# Every test: the Rust workspace (cargo test), then the Python package (crates/py, built with
# maturin into a virtual environment under the target directory) and its pytest suite.
#
# The last line names every check that was skipped and why, or says that none was: a test
# that skips itself appends a line to $ENTROBOT_SKIP_LOG (libtest would swallow its message),
# `#[ignore]`d Rust tests are read from cargo's output, pytest's skips from its JUnit report.
set -euo pipefail
cd "$(dirname "$0")/.."

target_dir="${CARGO_TARGET_DIR:-$PWD/target}"
mkdir -p "$target_dir"
target_dir="$(cd "$target_dir" && pwd)" # absolute: pytest runs in tests/python
export ENTROBOT_SKIP_LOG="$target_dir/test-skipped.txt"
: > "$ENTROBOT_SKIP_LOG"
cargo_log="$target_dir/test-cargo.log"
junit="$target_dir/test-pytest.xml"
rm -f "$junit"

# Printed however the script ends, so a skip is never hidden behind a failure either.
skipped_line() {
  local status=$?
  if [ -f "$cargo_log" ]; then
    sed -nE -e 's/^test (.+) \.\.\. ignored, (.+)$/Rust test \1: #[ignore]: \2/p' \
      -e 's/^test (.+) \.\.\. ignored$/Rust test \1: #[ignore] (no reason given)/p' \
      "$cargo_log" >> "$ENTROBOT_SKIP_LOG"
  fi
  if [ -f "$junit" ]; then
    python3 - "$junit" >> "$ENTROBOT_SKIP_LOG" <<'PY'
import sys
import xml.etree.ElementTree as ET

for case in ET.parse(sys.argv[1]).iter("testcase"):
    for skip in case.iter("skipped"):
        why = (skip.get("message") or "").strip()
        print(f"pytest {case.get('classname')}.{case.get('name')}: {why}")
PY
  fi
  local n
  n=$(grep -c . "$ENTROBOT_SKIP_LOG" || true)
  if [ "$n" -eq 0 ]; then
    echo "== skipped: none (every check ran)"
  else
    echo "== skipped: $n check(s) — $(paste -sd ';' "$ENTROBOT_SKIP_LOG" | sed 's/;/; /g')"
  fi
  return "$status"
}
trap skipped_line EXIT

echo "== cargo test --workspace"
cargo test --workspace 2>&1 | tee "$cargo_log"

# The Python tests replay the CLI's learning.csv: build the CLI (dev profile, as cargo test).
cargo build -p entrobot-cli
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
(cd tests/python && "$venv/bin/python" -m pytest -q -rs -p no:cacheprovider --junitxml="$junit" .)
status=$?
set -e
if [ "$status" -eq 5 ]; then
  echo "error: pytest collected no tests" >&2
  exit 1
fi
exit "$status"
