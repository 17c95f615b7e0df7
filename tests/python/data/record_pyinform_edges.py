"""Records what the real PyInform 0.2.0 (pip's pyinform==0.2.0, Inform 1.0.0 bundled) returns
or raises on edge cases, into pyinform_edges.json (run by hand, not by pytest):

    python tests/python/data/record_pyinform_edges.py   # with pyinform==0.2.0 installed

Each record: module, function, args, kwargs and either the result (a float, or a nested list
with its shape; floats as repr strings so -0.0, nan and inf survive JSON) or the exception's
type and message. The cases: series no longer than the history, one-row 2-D arrays against
1-D arrays, constant series (the sign of zero of every local value), empty and negative
input, small seeded random series whose local values are compared bit for bit, and a wide
alphabet."""

import json
import sys
from pathlib import Path

import numpy as np
import pyinform

OUT = Path(__file__).with_name("pyinform_edges.json")
rng = np.random.default_rng(15)
r = lambda *shape: rng.integers(0, 3, size=shape).tolist()  # noqa: E731

CASES = []


def case(module, function, *args, **kwargs):
    CASES.append({"module": module, "function": function, "args": list(args), "kwargs": kwargs})


const, const2 = [1, 1, 1, 1, 1], [[2, 2, 2], [2, 2, 2]]
for local in (False, True):
    for series in (const, const2):
        case("blockentropy", "block_entropy", series, 1, local=local)
        case("blockentropy", "block_entropy", series, 2, local=local)
        case("activeinfo", "active_info", series, 1, local=local)
        case("entropyrate", "entropy_rate", series, 1, local=local)
        case("mutualinfo", "mutual_info", series, series, local=local)
        case("conditionalentropy", "conditional_entropy", series, series, local=local)
        case("relativeentropy", "relative_entropy", series, series, local=local)
        case("transferentropy", "transfer_entropy", series, series, 1, local=local)
    case("transferentropy", "transfer_entropy", const, const, 1, condition=const, local=local)
# Series no longer than the history; k = 0; k < 0 (a C unsigned long: huge).
for k, series in [(1, [1]), (2, [1, 1]), (2, [0, 1]), (3, [0, 1, 0]), (0, [0, 1]), (-1, [0, 1])]:
    case("blockentropy", "block_entropy", series, k)
    case("activeinfo", "active_info", series, k)
    case("entropyrate", "entropy_rate", series, k)
    case("transferentropy", "transfer_entropy", series, series, k)
case("blockentropy", "block_entropy", [[1], [0]], 1)
# One-row 2-D against 1-D.
case("mutualinfo", "mutual_info", [[0, 1, 0]], [0, 1, 0])
case("conditionalentropy", "conditional_entropy", [[0, 1, 0]], [0, 1, 0])
case("relativeentropy", "relative_entropy", [[0, 1, 0]], [0, 1, 0])
case("transferentropy", "transfer_entropy", [[0, 1, 0, 1]], [0, 1, 0, 1], 1)
case("transferentropy", "transfer_entropy", [[0, 1, 0, 1]], [[0, 1, 0, 1]], 1, condition=[0, 1, 1, 0])
case("transferentropy", "transfer_entropy", [0, 1, 0, 1], [0, 1, 0, 1], 1, condition=[[0, 1, 1, 0]])
for local in (False, True):
    case("blockentropy", "block_entropy", [[0, 1, 0, 1]], 1, local=local)
    case("blockentropy", "block_entropy", [0, 1, 0, 1], 1, local=local)
    case("mutualinfo", "mutual_info", [[0, 1, 0, 1]], [[0, 1, 1, 1]], local=local)
    case("mutualinfo", "mutual_info", [0, 1, 0, 1], [0, 1, 1, 1], local=local)
    case("conditionalentropy", "conditional_entropy", [[0, 1, 1, 1]], [[0, 1, 0, 1]], local=local)
    case("conditionalentropy", "conditional_entropy", [0, 1, 1, 1], [0, 1, 0, 1], local=local)
# Empty and negative input.
case("blockentropy", "block_entropy", [], 1)
case("blockentropy", "block_entropy", [[]], 1)
case("mutualinfo", "mutual_info", [], [])
case("blockentropy", "block_entropy", [0, -1], 1)
case("mutualinfo", "mutual_info", [0, -1], [0, 1])
case("transferentropy", "transfer_entropy", [0, 1, 0], [0, 1, 0], 1, condition=[0, -1, 0])
# Seeded random series: local values bit for bit.
for k in (1, 2, 3):
    x, x2 = r(40), r(3, 20)
    for series in (x, x2):
        case("blockentropy", "block_entropy", series, k, local=True)
        case("activeinfo", "active_info", series, k, local=True)
        case("entropyrate", "entropy_rate", series, k, local=True)
        case("transferentropy", "transfer_entropy", series, r(*np.shape(series)), k, local=True)
    case("transferentropy", "transfer_entropy", x, r(40), k, condition=r(40), local=True)
    case("transferentropy", "transfer_entropy", x, r(40), k, condition=r(2, 40), local=True)
for shape in ((40,), (3, 20)):
    x, y = r(*shape), r(*shape)
    case("mutualinfo", "mutual_info", x, y, local=True)
    case("conditionalentropy", "conditional_entropy", x, y, local=True)
    case("relativeentropy", "relative_entropy", x, y, local=True)
# A wide alphabet (uint32 symbols; joint spaces too large for dense tables).
w = np.random.default_rng(16).integers(0, 1000, size=(2, 120)).tolist()
case("blockentropy", "block_entropy", w[0], 3, local=True)
case("activeinfo", "active_info", w, 2, local=True)
case("mutualinfo", "mutual_info", w[0], w[1], local=True)
case("conditionalentropy", "conditional_entropy", w[0], w[1], local=True)


def encode(v):
    if isinstance(v, np.ndarray):
        return {"shape": list(v.shape), "values": [repr(float(f)) for f in v.ravel()]}
    return {"value": repr(float(v))}


for c in CASES:
    f = getattr(getattr(pyinform, c["module"]), c["function"])
    try:
        c["result"] = encode(f(*c["args"], **c["kwargs"]))
    except Exception as e:  # noqa: BLE001 - recording whatever PyInform raises
        c["raises"] = {"type": type(e).__name__, "message": str(e)}
OUT.write_text(json.dumps(CASES, indent=None, separators=(",", ":")) + "\n")
print(f"{len(CASES)} cases written to {OUT}", file=sys.stderr)
