#!/usr/bin/env bash
# Compare entrobot-info with PyInform on the benchmark figures (10^7 symbols by default).
#
#   bash benches/compare_pyinform.sh [N] [REPS]
#
# Creates a venv under target/ (or $CARGO_TARGET_DIR), installs pyinform and numpy, writes
# x = numpy.random.default_rng(1).integers(0, 5, size=N, dtype=numpy.int32) as one byte per
# symbol, times PyInform in Python on the int32 array and entrobot-info through the release
# example crates/info/examples/compare.rs on the same bytes (y[t] = min(x[t], x[t-1]) on both
# sides, computed outside the timings), and prints per figure: PyInform ms, entrobot ms, ratio,
# and both values. Wall-clock medians over REPS runs after one warm-up (minima printed too: on
# a shared machine they are the steadier figure).
#
# A second table times, in one Python process on the same x and y, the measures PyInform has
# beyond those five, global and local, through the Python package: PyInform's call against the
# same call to entrobot.compat.pyinform (the package is installed into the venv with `pip
# install .`), interleaved run by run, medians (minima) and their ratio, the mean values of
# both and whether the results agree (shapes, values to 1e-9).
set -euo pipefail
cd "$(dirname "$0")/.."
N="${1:-10000000}"
REPS="${2:-7}"
TARGET="${CARGO_TARGET_DIR:-target}"
VENV="$TARGET/bench-venv"
DATA="$TARGET/bench-data"
mkdir -p "$DATA"

if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
fi
"$VENV/bin/pip" install -q pyinform==0.2.0 numpy
"$VENV/bin/pip" install -q --no-deps --force-reinstall .
"$VENV/bin/pip" install -q gymnasium

X="$DATA/x_$N.u8"
"$VENV/bin/python" - "$N" "$X" <<'PY'
import sys, numpy
n, path = int(sys.argv[1]), sys.argv[2]
x = numpy.random.default_rng(1).integers(0, 5, size=n, dtype=numpy.int32)
x.astype(numpy.uint8).tofile(path)
PY

cargo build --release -q -p entrobot-info --example compare
"$TARGET/release/examples/compare" "$X" "$REPS" > "$DATA/entrobot.tsv" 2> "$DATA/entrobot-wall.txt"

"$VENV/bin/python" - "$X" "$REPS" "$DATA/entrobot.tsv" <<'PY'
import sys, time, numpy
from pyinform import block_entropy, active_info, mutual_info, transfer_entropy

path, reps, ours_path = sys.argv[1], int(sys.argv[2]), sys.argv[3]
x = numpy.fromfile(path, dtype=numpy.uint8).astype(numpy.int32)
y = x.copy()
y[1:] = numpy.minimum(x[1:], x[:-1])

min_ms = {}
def median_ms(f, name):
    out = f()  # warm-up
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        out = f()
        times.append((time.perf_counter() - t) * 1e3)
    times.sort()
    min_ms[name] = times[0]
    return times[len(times) // 2], out

figures = [
    ("plugin_H", lambda: block_entropy(x, 1)),
    ("block_H_1..8", lambda: [block_entropy(x, k) for k in range(1, 9)]),
    ("AIS_k3", lambda: active_info(x, 3)),
    ("MI_xy", lambda: mutual_info(x, y)),
    ("TE_x_to_y_k1", lambda: transfer_entropy(x, y, 1)),
]
ours = {}
for line in open(ours_path):
    name, ms, vals = line.rstrip("\n").split("\t")
    ours[name] = (float(ms), [float(v) for v in vals.split(",")])

print(f"n = {len(x)}, medians of {reps} runs")
print(f"{'figure':<14} {'PyInform ms':>12} {'entrobot ms':>12} {'ratio':>7}  values (PyInform | entrobot)")
worst = 0.0
for name, f in figures:
    ms, val = median_ms(f, name)
    vals = val if isinstance(val, list) else [val]
    oms, ovals = ours[name]
    diff = max(abs(a - b) / max(abs(a), 1e-300) if a != 0 else abs(b) for a, b in zip(vals, ovals))
    worst = max(worst, diff)
    fmt = lambda vs: ",".join(f"{v:.12g}" for v in vs)
    print(f"{name:<14} {ms:>12.2f} {oms:>12.2f} {ms / oms:>6.1f}x  {fmt(vals)} | {fmt(ovals)}  (max rel diff {diff:.1e})")
print(f"largest relative difference of values: {worst:.1e}")
print("PyInform minima (ms): " + ", ".join(f"{k} {v:.2f}" for k, v in min_ms.items()))
PY
echo "entrobot minimum and median (per figure, in order):"
cat "$DATA/entrobot-wall.txt"

"$VENV/bin/python" - "$X" "$REPS" <<'PY'
import sys, time, numpy
import pyinform as p
import entrobot.compat.pyinform as e

path, reps = sys.argv[1], int(sys.argv[2])
x = numpy.fromfile(path, dtype=numpy.uint8).astype(numpy.int32)
y = x.copy()
y[1:] = numpy.minimum(x[1:], x[:-1])
c = numpy.roll(x, 3)  # a background series for the conditional transfer entropy

def value(v):
    return float(numpy.nanmean(v)) if isinstance(v, numpy.ndarray) else float(v)

def same(a, b):
    """Whether the two results agree: equal shapes, values to 1e-9 (nan where nan)."""
    a, b = numpy.asarray(a, dtype=float), numpy.asarray(b, dtype=float)
    return a.shape == b.shape and bool(numpy.allclose(a, b, rtol=1e-9, atol=1e-12, equal_nan=True))

cc = numpy.stack([c, numpy.roll(x, 5)])  # two background series

figures = [
    ("entropy_rate_k3", lambda m: m.entropy_rate(x, 3)),
    ("cond_H_y|x", lambda m: m.conditional_entropy(x, y)),
    ("relative_H", lambda m: m.relative_entropy(x, y)),
    ("cond_TE_k1", lambda m: m.transfer_entropy(x, y, 1, condition=c)),
    ("cond_TE_k1_2bg", lambda m: m.transfer_entropy(x, y, 1, condition=cc)),
    ("local_H_k3", lambda m: m.block_entropy(x, 3, local=True)),
    ("local_AIS_k3", lambda m: m.active_info(x, 3, local=True)),
    ("local_ER_k3", lambda m: m.entropy_rate(x, 3, local=True)),
    ("local_MI", lambda m: m.mutual_info(x, y, local=True)),
    ("local_cond_H", lambda m: m.conditional_entropy(x, y, local=True)),
    ("local_rel_H", lambda m: m.relative_entropy(x, y, local=True)),
    ("local_TE_k1", lambda m: m.transfer_entropy(x, y, 1, local=True)),
    ("local_cond_TE", lambda m: m.transfer_entropy(x, y, 1, condition=c, local=True)),
]
print()
print(f"Python calls, n = {len(x)}, medians (minima) of {reps} runs: PyInform 0.2.0 against entrobot.compat.pyinform")
print(f"{'figure':<16} {'PyInform ms':>16} {'entrobot ms':>16} {'ratio (of minima)':>17}  mean values (PyInform | entrobot)")
# Interleaved (PyInform, entrobot, PyInform, …) so that a change of load hits both sides.
for name, f in figures:
    pv, ev = f(p), f(e)  # warm-up
    pt, et = [], []
    for _ in range(reps):
        for side, ts in ((p, pt), (e, et)):
            t = time.perf_counter()
            f(side)
            ts.append((time.perf_counter() - t) * 1e3)
    pt.sort(); et.sort()
    pm, pmin, em, emin = pt[reps // 2], pt[0], et[reps // 2], et[0]
    ok = "same" if same(pv, ev) else "DIFFERENT"
    print(f"{name:<16} {pm:>8.1f} ({pmin:>6.1f}) {em:>8.1f} ({emin:>6.1f}) {pm / em:>6.1f}x ({pmin / emin:>4.1f}x)  {value(pv):.12g} | {value(ev):.12g}  {ok}")
PY
