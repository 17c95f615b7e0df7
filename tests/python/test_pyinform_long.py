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
