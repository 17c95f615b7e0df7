#!/usr/bin/env python3
"""Recompute the reference vectors of tests/vectors from the peer libraries.

    python tests/vectors/regenerate.py           # recompute, compare with the files, exit 1 on a difference
    python tests/vectors/regenerate.py --write   # recompute and rewrite the files

Run it through `bash tests/vectors/regenerate.sh`, which installs the pinned libraries into a
virtual environment first. Values of JIDT (a Java library) and ndd (a Fortran extension that no
longer builds with current numpy) cannot be recomputed here: they are carried over from the
files as recorded, and listed as such. Every value is in bits and rounded to 12 significant
digits; the comparison tolerance is 1e-9 relative or 1e-12 absolute, the one the Rust tests use.
"""

import argparse
import hashlib
import json
import math
import sys
from collections import Counter
from ctypes import POINTER, byref, c_double, c_int, c_ulong
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
N_1E5 = 100_000
# The series is cut from the 10^7-symbol series of the performance comparison
# (benches/compare_pyinform.sh): the same generator call, so both agree on every symbol.
N_FULL = 10_000_000
# Libraries whose values are kept as recorded (see the module doc).
RECORDED = ("jidt", "ndd")


def round12(v):
    if isinstance(v, float) and math.isnan(v):
        return "nan"
    return float(f"{float(v):.12g}")


# ---------------------------------------------------------------- plain numpy, from counts


def plugin(counts):
    c = np.asarray([n for n in counts if n > 0], dtype=np.float64)
    p = c / c.sum()
    return float(-(p * np.log2(p)).sum())


def windows(x, length):
    return [tuple(x[i : i + length]) for i in range(len(x) - length + 1)]


def np_block(x, length):
    return plugin(Counter(windows(x, length)).values())


def np_split(x, k, tail):
    """H(head), H(tail), H(whole) over the windows of length k + tail."""
    w = windows(x, k + tail)
    return (
        plugin(Counter(t[:k] for t in w).values()),
        plugin(Counter(t[k:] for t in w).values()),
        plugin(Counter(w).values()),
    )


def np_ais(x, k):
    hp, hn, hj = np_split(x, k, 1)
    return hp + hn - hj


def np_rate(x, k):
    hp, _, hj = np_split(x, k, 1)
    return hj - hp


def np_excess(x, k):
    hp, hf, hj = np_split(x, k, k)
    return hp + hf - hj


def np_mi(x, y):
    pairs = list(zip(x, y))
    return (
        plugin(Counter(x).values())
        + plugin(Counter(y).values())
        - plugin(Counter(pairs).values())
    )


def np_te(x, y):
    """TE x -> y with target history 1: I(x_{t-1}; y_t | y_{t-1}) over the n - 1 windows."""
    rows = [(x[t - 1], y[t], y[t - 1]) for t in range(1, len(x))]

    def h(f):
        return plugin(Counter(f(r) for r in rows).values())

    return h(lambda r: (r[0], r[2])) + h(lambda r: (r[1], r[2])) - h(lambda r: r[2]) - h(lambda r: r)


# ---------------------------------------------------------------- PyInform (libinform 1.0.0)


def pyinform_excess(series, k):
    """libinform's excess entropy, which PyInform 0.2.0 does not wrap: called through ctypes."""
    from pyinform import _inform

    f = _inform.inform_excess_entropy
    f.argtypes = [POINTER(c_int), c_ulong, c_ulong, c_int, c_ulong, POINTER(c_int)]
    f.restype = c_double
    xs = np.ascontiguousarray(series, np.int32)
    n, m = (1, xs.shape[0]) if xs.ndim == 1 else xs.shape
    err = c_int(0)
    v = f(xs.ctypes.data_as(POINTER(c_int)), n, m, max(2, int(xs.max()) + 1), k, byref(err))
    assert err.value == 0, f"inform_excess_entropy error {err.value}"
    return v


# ---------------------------------------------------------------- dit


def dit_dist(rows):
    import dit

    c = Counter(rows)
    total = sum(c.values())
    outcomes = sorted(c)
    return dit.Distribution(outcomes, [c[o] / total for o in outcomes])


def dit_block(x, length):
    import dit

    return dit.shannon.entropy(dit_dist(windows(x, length)))


def dit_ais(x, k):
    import dit

    d = dit_dist(windows(x, k + 1))
    return dit.shannon.mutual_information(d, list(range(k)), [k])


def dit_rate(x, k):
    import dit

    d = dit_dist(windows(x, k + 1))
    return dit.shannon.conditional_entropy(d, [k], list(range(k)))


def dit_mi(x, y):
    import dit

    return dit.shannon.mutual_information(dit_dist(list(zip(x, y))), [0], [1])


# ---------------------------------------------------------------- infomeasure


def im_entropy(x, approach):
    import infomeasure as im

    return im.entropy(np.asarray(x), approach=approach, base=2)


def im_mi(x, y):
    import infomeasure as im

    return im.mutual_information(np.asarray(x), np.asarray(y), approach="discrete", base=2)


def im_te(x, y):
    import infomeasure as im

    return im.transfer_entropy(np.asarray(x), np.asarray(y), approach="discrete", base=2)


# ---------------------------------------------------------------- the two files


def small_case_values(x):
    from dit.inference.estimators import entropy_1, entropy_2
    from pyinform import active_info, block_entropy, entropy_rate

    n = len(x)
    k_obs = len(set(x))
    return {
        "numpy": {
            "H1": np_block(x, 1),
            "H2": np_block(x, 2),
            "H3": np_block(x, 3),
            "AIS1": np_ais(x, 1),
            "AIS2": np_ais(x, 2),
            "h1": np_rate(x, 1),
            "h2": np_rate(x, 2),
            "E1": np_excess(x, 1),
            "E2": np_excess(x, 2),
            "H2_minus_H1": np_block(x, 2) - np_block(x, 1),
            "H3_minus_H2": np_block(x, 3) - np_block(x, 2),
        },
        "pyinform": {
            "H1": block_entropy(x, 1),
            "H2": block_entropy(x, 2),
            "H3": block_entropy(x, 3),
            "AIS1": active_info(x, 1),
            "AIS2": active_info(x, 2),
            "h1": entropy_rate(x, 1),
            "h2": entropy_rate(x, 2),
            "E1": pyinform_excess(x, 1),
            "E2": pyinform_excess(x, 2),
        },
        "dit": {
            "H1": dit_block(x, 1),
            "H2": dit_block(x, 2),
            "H3": dit_block(x, 3),
            "AIS1": dit_ais(x, 1),
            "h1": dit_rate(x, 1),
            "AIS2": dit_ais(x, 2),
            "h2": dit_rate(x, 2),
        },
        "bias_corrected_H1": {
            "infomeasure_discrete": im_entropy(x, "discrete"),
            "infomeasure_miller_madow": im_entropy(x, "miller_madow"),
            "infomeasure_grassberger": im_entropy(x, "grassberger"),
            "infomeasure_chao_shen": im_entropy(x, "chao_shen"),
            "infomeasure_nsb": im_entropy(x, "nsb"),
            "infomeasure_zhang": im_entropy(x, "zhang"),
            "infomeasure_shrink": im_entropy(x, "shrink"),
            "dit_entropy_1": entropy_1(x),
            "dit_entropy_2": entropy_2(x),
            "formula_miller_madow_K_observed": np_block(x, 1) + (k_obs - 1) / (2 * n * math.log(2)),
        },
    }


def small_cases():
    from dit.inference.estimators import entropy_0
    from pyinform import active_info, block_entropy, conditional_entropy, entropy_rate
    from pyinform import mutual_info, transfer_entropy

    out = {}
    for name, series in [
        ("s1_binary9", [0, 0, 1, 1, 1, 1, 0, 0, 0]),
        ("s2_binary10", [0, 0, 1, 1, 0, 1, 0, 1, 1, 0]),
        ("s3_period2_len12", [0, 1] * 6),
        ("s4_ternary12", [0, 1, 2, 0, 1, 2, 2, 1, 0, 0, 1, 2]),
        ("s5_constant6", [3] * 6),
    ]:
        counts = {
            str(length): {
                "".join(map(str, w)): c for w, c in sorted(Counter(windows(series, length)).items())
            }
            for length in (1, 2, 3)
        }
        out[name] = {
            "series": series,
            "alphabet_b": max(2, max(series) + 1),
            "n": len(series),
            "block_counts": counts,
            "values": small_case_values(series),
        }

    runs = [[0, 0, 1, 1, 1, 1, 0, 0, 0], [1, 0, 0, 1, 0, 0, 1, 0, 0]]
    both = np.array(runs)
    concat = runs[0] + runs[1]
    out["ensemble_2x9"] = {
        "series": runs,
        "alphabet_b": 2,
        "values": {
            # PyInform's 2-D input pools counts over the rows, no window crossing rows.
            "pyinform_pooled_2d": {
                "H2": block_entropy(both, 2),
                "AIS2": active_info(both, 2),
                "h2": entropy_rate(both, 2),
                "E2": pyinform_excess(both, 2),
            },
            "pyinform_mean_of_each": {
                "H2": float(np.mean([block_entropy(r, 2) for r in runs])),
                "AIS2": float(np.mean([active_info(r, 2) for r in runs])),
            },
            "pyinform_concatenated_1d": {
                "H2": block_entropy(concat, 2),
                "AIS2": active_info(concat, 2),
            },
            "dit_concatenated_1d": {"H2": entropy_0(concat, 2)},
        },
    }

    xs = [0] * 16 + [1] * 4
    ys = [0, 0] + [1] * 14 + [0, 0, 0, 1]
    out["mi_pair_20"] = {
        "xs": xs,
        "ys": ys,
        "values": {
            "numpy": {"MI": np_mi(xs, ys), "TE_x_to_y_k1": np_te(xs, ys)},
            "pyinform": {
                "MI": mutual_info(xs, ys),
                "H_y_given_x": conditional_entropy(xs, ys),
                "TE_x_to_y_k1": transfer_entropy(xs, ys, 1),
            },
            "dit": {"MI": dit_mi(xs, ys)},
            "infomeasure": {"MI": im_mi(xs, ys), "TE_x_to_y_k1": im_te(xs, ys)},
        },
    }
    return out


def series_1e5(x):
    from dit.inference.estimators import entropy_0, entropy_1
    from pyinform import active_info, block_entropy, entropy_rate, mutual_info, transfer_entropy
    from pyinform.dist import Dist
    from pyinform.shannon import entropy as pyinform_shannon
    from scipy.stats import entropy as scipy_entropy

    y = x.copy()
    y[1:] = np.minimum(x[1:], x[:-1])
    xl, yl = x.tolist(), y.tolist()
    counts_x = np.bincount(x, minlength=5)
    past3 = [a * 25 + b * 5 + c for a, b, c in zip(xl, xl[1:], xl[2:])][:-1]
    nxt = xl[3:]
    h = plugin(counts_x)
    return {
        "series": {
            "sha256_x_u8": hashlib.sha256(x.astype(np.uint8).tobytes()).hexdigest(),
            "sha256_y_u8": hashlib.sha256(y.astype(np.uint8).tobytes()).hexdigest(),
            "counts_x": counts_x.tolist(),
            "counts_y": np.bincount(y, minlength=5).tolist(),
        },
        "a_entropy_plugin_bits": {
            "numpy_bincount": h,
            "scipy_stats_entropy": scipy_entropy(counts_x, base=2),
            "pyinform_shannon_Dist": pyinform_shannon(Dist(counts_x.tolist())),
            "pyinform_block_entropy_k1": block_entropy(x, 1),
            "infomeasure_discrete": im_entropy(x, "discrete"),
            "dit_entropy_0": entropy_0(xl, 1),
        },
        "a2_entropy_bias_corrected_bits": {
            "infomeasure_miller_madow": im_entropy(x, "miller_madow"),
            "infomeasure_grassberger": im_entropy(x, "grassberger"),
            "infomeasure_chao_shen": im_entropy(x, "chao_shen"),
            "infomeasure_nsb": im_entropy(x, "nsb"),
            "dit_entropy_1": entropy_1(xl, 1),
        },
        "b_block_entropy_bits_k1..8": {
            "numpy_encode_bincount": [np_block(xl, k) for k in range(1, 9)],
            "pyinform_block_entropy": [block_entropy(x, k) for k in range(1, 9)],
            "dit_entropy_0": [entropy_0(xl, k) for k in range(1, 9)],
        },
        "c_active_info_k3_bits": {
            "numpy": np_ais(xl, 3),
            "pyinform": active_info(x, 3),
            "dit": dit_ais(xl, 3),
            "infomeasure_mi_on_encoded_past": im_mi(past3, nxt),
        },
        "c2_entropy_rate_k3_bits": {
            "numpy": np_rate(xl, 3),
            "pyinform": entropy_rate(x, 3),
            "dit": dit_rate(xl, 3),
        },
        "c3_excess_entropy_k3_bits": {
            "numpy": np_excess(xl, 3),
            "pyinform": pyinform_excess(x, 3),
        },
        "d_mutual_info_bits": {
            "numpy": np_mi(xl, yl),
            "pyinform": mutual_info(x, y),
            "infomeasure_discrete": im_mi(x, y),
            "dit": dit_mi(xl, yl),
        },
        "d2_transfer_entropy_x_to_y_k1_bits": {
            "numpy": np_te(xl, yl),
            "pyinform": transfer_entropy(x, y, 1),
            "infomeasure_discrete": im_te(x, y),
        },
    }


# ---------------------------------------------------------------- compare or write


def close(got, want):
    if want == "nan" or got == "nan":
        return got == want
    if isinstance(want, (int, float)) and isinstance(got, (int, float)):
        return abs(got - want) <= max(1e-9 * abs(want), 1e-12)
    return got == want


def merge(path, computed, stored, report):
    """Walk `computed` and compare each leaf with `stored`; put the rounded value into `stored`
    where it differs."""
    for key, value in computed.items():
        where = f"{path}.{key}"
        if isinstance(value, dict):
            merge(where, value, stored.setdefault(key, {}), report)
            continue
        if isinstance(value, list) and value and isinstance(value[0], float):
            value = [round12(v) for v in value]
        elif isinstance(value, (float, np.floating)):
            value = round12(value)
        old = stored.get(key)
        if isinstance(value, list) and isinstance(old, list) and len(value) == len(old):
            same = all(close(a, b) for a, b in zip(value, old))
        else:
            same = close(value, old)
        if same:
            # Keep the recorded digits: a last-digit wobble within the tolerance is no change.
            report["checked"].append(where)
        else:
            report["differ"].append(f"{where}: file {old!r}, now {value!r}")
            stored[key] = value


def recorded(path, stored, report):
    for key, value in stored.items():
        where = f"{path}.{key}"
        if any(key.startswith(lib) for lib in RECORDED):
            report["recorded"].append(where)
        elif isinstance(value, dict):
            recorded(where, value, report)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--write", action="store_true", help="rewrite the files with the values computed")
    args = ap.parse_args()

    x_full = np.random.default_rng(1).integers(0, 5, size=N_FULL, dtype=np.int32)
    x = x_full[:N_1E5]
    report = {"checked": [], "differ": [], "recorded": []}

    u8 = HERE / "x_1e5.u8"
    if u8.read_bytes() != x.astype(np.uint8).tobytes():
        report["differ"].append("x_1e5.u8: bytes differ from the generator's")
        if args.write:
            u8.write_bytes(x.astype(np.uint8).tobytes())

    for name, computed in [("small_cases.json", small_cases()), ("series_1e5.json", series_1e5(x))]:
        path = HERE / name
        stored = json.loads(path.read_text())
        merge(name, computed, stored, report)
        recorded(name, stored, report)
        if args.write:
            path.write_text(json.dumps(stored, indent=1))

    print(f"{len(report['checked'])} values recomputed and equal to the files")
    print(f"{len(report['recorded'])} kept as recorded (JIDT, ndd): " + ", ".join(report["recorded"]))
    for line in report["differ"]:
        print(f"DIFFERS {line}")
    if report["differ"] and not args.write:
        print(f"{len(report['differ'])} values differ (run with --write to take the new ones)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
