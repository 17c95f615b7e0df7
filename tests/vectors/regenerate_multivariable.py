#!/usr/bin/env python3
"""Recompute tests/vectors/multivariable_dit.json: dit's values of the quantities entrobot's
measures over several variables share with it.

    python tests/vectors/regenerate_multivariable.py           # recompute, compare, exit 1 on a difference
    python tests/vectors/regenerate_multivariable.py --write   # recompute and rewrite the file

Run through `bash tests/vectors/regenerate.sh` (which installs the pinned numpy and dit). The
series are drawn from `numpy.random.default_rng(seed)` and stored in full, so the Rust and
Python tests need neither library. What dit computes, on the empirical distribution of the
same-time (or window) tuples:

- `pid`: `dit.pid.PID_WB` (Williams–Beer I_min) — every lattice node's `I_min` (`get_red`)
  and partial information (`get_pi`), nodes named by dit as tuples of tuples of source indices;
- `integration`: `dit.multivariate.total_correlation` of the variables;
- `flow`: `dit.multivariate.coinformation([A, B], S)`, the conditional mutual information of
  the joint states of the source group A and the target group B given the background S;
- `effective_info`: `dit.shannon.mutual_information` of the cause/effect distribution
  `p(i) · tpm[i][j]`;
- `separable`: `I(past k; next)` plus, per source, `I(source_{t−1}; next | past k)`, each
  with `dit.shannon` on the windows of length k + 1.

Values are in bits, rounded to 12 significant digits; the tolerance is 1e-9 absolute.
"""

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
OUT = HERE / "multivariable_dit.json"


def r12(v):
    return float(f"{float(v):.12g}")


def dist(rows):
    import dit

    c = Counter(tuple(int(v) for v in r) for r in rows)
    outcomes = sorted(c)
    total = sum(c.values())
    return dit.Distribution(outcomes, [c[o] / total for o in outcomes])


def pid_case(seed, n_sources, n, b):
    from dit.pid import PID_WB

    rng = np.random.default_rng(seed)
    sources = rng.integers(0, b, size=(n_sources, n))
    noise = rng.integers(0, 2, size=n)
    # a stimulus that depends on the sources, with noise: synergy and redundancy both present
    stimulus = (sources.sum(axis=0) + noise * (sources[0] > 0)) % (b + 1)
    d = dist(np.vstack([sources, stimulus]).T)
    p = PID_WB(d, [[i] for i in range(n_sources)], [n_sources])
    nodes = [
        {"sources": [list(s) for s in node], "imin": r12(p.get_red(node)), "pi": r12(p.get_pi(node))}
        for node in sorted(p._lattice, key=lambda x: (len(x), x))
    ]
    return {"seed": seed, "stimulus": stimulus.tolist(), "sources": sources.tolist(), "nodes": nodes}


def integration_case(seed, m, n, b):
    import dit

    rng = np.random.default_rng(seed)
    base = rng.integers(0, b, size=n)
    vars_ = [np.where(rng.random(n) < 0.7, base, rng.integers(0, b, size=n)) for _ in range(m)]
    d = dist(np.vstack(vars_).T)
    tc = dit.multivariate.total_correlation(d, [[i] for i in range(m)])
    return {"seed": seed, "variables": [v.tolist() for v in vars_], "integration": r12(tc)}


def flow_case(seed, n_src, n_dst, n_back, n, b):
    import dit

    rng = np.random.default_rng(seed)
    back = rng.integers(0, b, size=(n_back, n))
    src = rng.integers(0, b, size=(n_src, n))
    dst = (src[:1] + (back[:1] if n_back else 0) + rng.integers(0, 2, size=(n_dst, n))) % b
    rows = np.vstack([src, dst, back]).T
    d = dist(rows)
    a = list(range(n_src))
    bb = list(range(n_src, n_src + n_dst))
    s = list(range(n_src + n_dst, n_src + n_dst + n_back))
    v = dit.multivariate.coinformation(d, [a, bb], s) if s else dit.shannon.mutual_information(d, a, bb)
    return {"seed": seed, "source": src.tolist(), "target": dst.tolist(), "background": back.tolist(),
            "flow": r12(v)}


def effective_case(seed, n, uniform):
    import dit

    rng = np.random.default_rng(seed)
    tpm = rng.random((n, n)) ** 3
    tpm /= tpm.sum(axis=1, keepdims=True)
    p = np.full(n, 1 / n) if uniform else rng.dirichlet(np.ones(n))
    outcomes, probs = [], []
    for i in range(n):
        for j in range(n):
            if p[i] * tpm[i, j] > 0:
                outcomes.append((i, j))
                probs.append(p[i] * tpm[i, j])
    d = dit.Distribution(outcomes, probs)
    ei = dit.shannon.mutual_information(d, [0], [1])
    return {"seed": seed, "tpm": tpm.tolist(), "intervention": None if uniform else p.tolist(),
            "effective_info": r12(ei)}


def separable_case(seed, n_sources, n, b, k):
    import dit

    rng = np.random.default_rng(seed)
    sources = rng.integers(0, b, size=(n_sources, n))
    target = np.empty(n, dtype=np.int64)
    target[0] = 0
    for t in range(1, n):
        target[t] = (sources[0, t - 1] + (target[t - 1] if rng.random() < 0.5 else 0)) % b
    windows = [list(target[t - k : t + 1]) for t in range(k, n)]
    past, nxt = list(range(k)), [k]
    s = dit.shannon.mutual_information(dist(windows), past, nxt)
    for src in sources:
        rows = [w + [int(src[t - 1])] for w, t in zip(windows, range(k, n))]
        s += dit.multivariate.coinformation(dist(rows), [[k + 1], nxt], past)
    return {"seed": seed, "sources": sources.tolist(), "target": target.tolist(), "k": k,
            "separable_info": r12(s)}


def compute():
    import dit

    return {
        "source": "dit " + dit.__version__ + ", numpy " + np.__version__
        + " (see tests/vectors/regenerate_multivariable.py for what each value is)",
        "pid": [pid_case(11, 2, 300, 2), pid_case(12, 2, 200, 3), pid_case(13, 3, 400, 2)],
        "integration": [integration_case(21, 2, 200, 3), integration_case(22, 4, 300, 2)],
        "flow": [flow_case(31, 1, 1, 0, 200, 3), flow_case(32, 2, 1, 1, 300, 2),
                 flow_case(33, 1, 2, 2, 300, 2)],
        "effective_info": [effective_case(41, 3, True), effective_case(42, 5, False)],
        "separable": [separable_case(51, 1, 300, 2, 1), separable_case(52, 2, 300, 3, 2)],
    }


def numbers(v, path=""):
    if isinstance(v, dict):
        for k, x in v.items():
            yield from numbers(x, f"{path}.{k}")
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from numbers(x, f"{path}[{i}]")
    elif isinstance(v, float):
        yield path, v


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help="rewrite the file with the new values")
    args = ap.parse_args()
    new = compute()
    if args.write or not OUT.exists():
        OUT.write_text(json.dumps(new, indent=1) + "\n")
        print(f"wrote {OUT}")
        return 0
    old = json.loads(OUT.read_text())
    differ = [
        (p, a, b)
        for (p, a), (_, b) in zip(numbers(new), numbers(old))
        if abs(a - b) > 1e-9
    ]
    for p, a, b in differ:
        print(f"differs: {p}: recomputed {a}, recorded {b}")
    print(f"{sum(1 for _ in numbers(new))} dit values compared, {len(differ)} differ")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
