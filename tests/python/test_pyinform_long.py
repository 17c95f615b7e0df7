"""entrobot.compat.pyinform on series longer than the prefix from which the conditional and
local transfer entropy guess PyInform's base (65 536 symbols): a larger state, or a negative
one, only after it must give what the base found from every state gives (the native API's
value here) or Inform's refusal."""

import numpy as np
import pytest

from entrobot import info
from entrobot.compat.pyinform import transferentropy as te
from entrobot.compat.pyinform.error import ENEGSTATE, InformError

N = 70_000


def series():
    rng = np.random.default_rng(3)
    x = rng.integers(0, 3, size=N).astype(np.int32)
    y = np.roll(x, 1) ^ rng.integers(0, 2, size=N).astype(np.int32)
    c = rng.integers(0, 2, size=N).astype(np.int32)
    return x, y, c


@pytest.mark.parametrize("late", ["source", "target", "condition"])
def test_a_state_first_seen_after_the_prefix(late):
    x, y, c = series()
    {"source": x, "target": y, "condition": c}[late][N - 5] = 7
    got = te.transfer_entropy(x, y, 1, condition=c)
    want = info.transfer_entropy(x, y, 1, given=c)
    assert got == pytest.approx(want, rel=1e-12, abs=1e-12)
    local = te.transfer_entropy(x, y, 2, condition=c, local=True)
    assert local.shape == (1, N - 2)
    assert local.mean() == pytest.approx(te.transfer_entropy(x, y, 2, condition=c), rel=1e-12)
    # Without a condition, the local values average to the native global value.
    plain = te.transfer_entropy(x, y, 1, local=True)
    assert plain.mean() == pytest.approx(info.transfer_entropy(x, y, 1), rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("late", ["source", "target", "condition"])
def test_a_negative_state_after_the_prefix_is_refused(late):
    x, y, c = series()
    {"source": x, "target": y, "condition": c}[late][N - 1] = -1
    for local in (False, True):
        with pytest.raises(InformError) as e:
            te.transfer_entropy(x, y, 1, condition=c, local=local)
        assert e.value.error_code.value == ENEGSTATE


def _plugin(rows):
    """Plug-in entropy in bits of the rows of a 2-D integer array (each row one outcome)."""
    _, counts = np.unique(rows, axis=0, return_counts=True)
    p = counts / counts.sum()
    return float(-(p * np.log2(p)).sum())


def _entropy_rate_by_hand(series, k):
    """H(window of k + 1) - H(its first k symbols), the windows pooled over the rows."""
    series = np.atleast_2d(series)
    windows = np.concatenate(
        [np.lib.stride_tricks.sliding_window_view(row, k + 1) for row in series]
    )
    return _plugin(windows) - _plugin(windows[:, :k])


@pytest.mark.parametrize("n", [N, N + 1])  # an even and an odd number of windows
@pytest.mark.parametrize("k", [1, 2, 3])
def test_the_entropy_rate_counted_from_int32_is_the_plug_in_rate(n, k):
    from entrobot.compat.pyinform import entropyrate

    rng = np.random.default_rng(k)
    x = rng.integers(0, 4, size=n).astype(np.int32)
    x[n - 3] = 9  # a state first seen after the prefix the base is guessed from
    assert entropyrate.entropy_rate(x, k) == pytest.approx(
        _entropy_rate_by_hand(x, k), rel=1e-12, abs=1e-12
    )
    xs = x[: 2 * (n // 2)].reshape(2, -1)
    assert entropyrate.entropy_rate(xs, k) == pytest.approx(
        _entropy_rate_by_hand(xs, k), rel=1e-12, abs=1e-12
    )


def test_a_periodic_series_has_zero_entropy_rate():
    from entrobot.compat.pyinform import entropyrate

    x = np.tile(np.array([0, 1, 2], dtype=np.int32), N // 3 + 1)
    assert entropyrate.entropy_rate(x, 2) == 0.0


def test_local_conditional_entropy_is_minus_log_p_of_y_given_x():
    from entrobot.compat.pyinform import conditionalentropy

    x, y, _ = series()
    y[N - 2] = 5  # late, beyond the guessed base
    local = conditionalentropy.conditional_entropy(x, y, local=True)
    pairs = x.astype(np.int64) * 16 + y
    _, inverse, joint = np.unique(pairs, return_inverse=True, return_counts=True)
    _, xinv, xcount = np.unique(x, return_inverse=True, return_counts=True)
    want = -np.log2(joint[inverse] / xcount[xinv])
    np.testing.assert_allclose(local, want, rtol=1e-12, atol=1e-12)
