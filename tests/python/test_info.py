import json

import numpy as np
import pytest

from entrobot import info


def close(a, b):
    assert a == pytest.approx(b, rel=1e-9, abs=1e-12)


@pytest.fixture(scope="module")
def small(vectors):
    return json.loads((vectors / "small_cases.json").read_text())


CASES = ["s1_binary9", "s2_binary10", "s3_period2_len12", "s4_ternary12", "s5_constant6"]


@pytest.mark.parametrize("case", CASES)
def test_small_cases(small, case):
    c = small[case]
    x = c["series"]
    v = c["values"]["pyinform"]
    for k in (1, 2, 3):
        close(info.block_entropy(x, k), v[f"H{k}"])
    for k in (1, 2):
        close(info.active_info(x, k), v[f"AIS{k}"])
        close(info.entropy_rate(x, k), v[f"h{k}"])
        close(info.excess_entropy(np.array(x), k), v[f"E{k}"])
        loc = info.active_info(x, k, local=True)
        assert loc.shape == (len(x) - k,)
        close(loc.mean(), v[f"AIS{k}"])
        close(info.entropy_rate(x, k, local=True).mean(), v[f"h{k}"])
    close(info.block_entropy(x, 2, local=True).mean(), v["H2"])
    bc = c["values"]["bias_corrected_H1"]
    close(info.entropy(x), bc["infomeasure_discrete"])
    close(info.entropy(x, "miller_madow"), bc["infomeasure_miller_madow"])
    close(info.entropy(x, "chao_shen"), bc["infomeasure_chao_shen"])
    close(info.entropy(x, "zhang"), bc["infomeasure_zhang"])
    close(info.entropy(x, "shrinkage"), bc["infomeasure_shrink"])
    if case != "s5_constant6":  # Grassberger peers go negative on a constant series (clamped)
        close(info.entropy(x, "grassberger"), bc["dit_entropy_2"])
        close(info.entropy(x, "grassberger1988"), bc["infomeasure_grassberger"])


def test_ensemble(small):
    c = small["ensemble_2x9"]
    v = c["values"]["pyinform_pooled_2d"]
    x = np.array(c["series"])
    close(info.block_entropy(x, 2), v["H2"])
    close(info.active_info(x, 2), v["AIS2"])
    close(info.entropy_rate(x, 2), v["h2"])
    close(info.excess_entropy(x, 2), v["E2"])
    loc = info.active_info(x, 2, local=True)
    assert loc.shape == (2, 7)
    close(loc.mean(), v["AIS2"])


def test_pair(small):
    c = small["mi_pair_20"]
    v = c["values"]["pyinform"]
    xs, ys = c["xs"], c["ys"]
    close(info.mutual_info(xs, ys), v["MI"])
    close(info.mutual_info(xs, ys, local=True).mean(), v["MI"])
    close(info.conditional_entropy(ys, given=xs), v["H_y_given_x"])
    close(info.conditional_entropy(ys, given=xs, local=True).mean(), v["H_y_given_x"])
    close(info.transfer_entropy(xs, ys, 1), v["TE_x_to_y_k1"])
    close(info.transfer_entropy(xs, ys, 1, local=True).mean(), v["TE_x_to_y_k1"])


def test_series_1e5(vectors):
    ref = json.loads((vectors / "series_1e5.json").read_text())
    x = np.fromfile(vectors / "x_1e5.u8", dtype=np.uint8)
    y = x.copy()
    y[1:] = np.minimum(x[1:], x[:-1])
    close(info.entropy(x), ref["a_entropy_plugin_bits"]["pyinform_shannon_Dist"])
    close(info.entropy(x, "miller_madow"), ref["a2_entropy_bias_corrected_bits"]["infomeasure_miller_madow"])
    for k, h in enumerate(ref["b_block_entropy_bits_k1..8"]["pyinform_block_entropy"], start=1):
        close(info.block_entropy(x, k), h)
    close(info.active_info(x, 3), ref["c_active_info_k3_bits"]["pyinform"])
    close(info.entropy_rate(x, 3), ref["c2_entropy_rate_k3_bits"]["pyinform"])
    close(info.excess_entropy(x, 3), ref["c3_excess_entropy_k3_bits"]["pyinform"])
    close(info.mutual_info(x, y), ref["d_mutual_info_bits"]["pyinform"])
    close(info.transfer_entropy(x, y.astype(np.int64), 1), ref["d2_transfer_entropy_x_to_y_k1_bits"]["pyinform"])


def test_errors():
    with pytest.raises(ValueError):
        info.block_entropy([], 1)
    with pytest.raises(ValueError, match="non-negative"):
        info.entropy([0, -1])
    with pytest.raises(ValueError, match="integer"):
        info.entropy([0.5, 1.0])
    with pytest.raises(ValueError, match="shapes"):
        info.mutual_info([0, 1, 0], [0, 1])
    with pytest.raises(ValueError):
        info.active_info([0, 1, 0], 5)
