"""The native API names the condition by keyword (issue 15 item 2), and its worked examples
(docstrings of entrobot.info and of the PyInform layer) hold."""

import doctest
import importlib
import warnings

import numpy as np
import pytest

from entrobot import info
from entrobot.compat.pyinform import conditionalentropy as pi_ce

X = [0, 0, 1, 1, 1, 1, 0, 0, 0]
Y = [1, 0, 0, 1, 0, 0, 1, 0, 0]


def test_conditional_entropy_is_h_of_x_given_the_keyword():
    # H(X | Y) = H(X, Y) − H(Y), from the plug-in entropies of the pairs and of Y.
    pairs = list(zip(X, Y))
    h = lambda seq: -sum(  # noqa: E731
        c / len(seq) * np.log2(c / len(seq)) for c in map(seq.count, set(seq))
    )
    expected = h(pairs) - h(Y)
    assert info.conditional_entropy(X, given=Y) == pytest.approx(expected, abs=1e-12)
    # PyInform's order is the other way round: the condition first.
    assert pi_ce.conditional_entropy(Y, X) == pytest.approx(expected, abs=1e-12)


def test_the_positional_form_warns_and_keeps_its_meaning():
    with pytest.warns(DeprecationWarning, match="given="):
        old = info.conditional_entropy(X, Y)
    assert old == info.conditional_entropy(X, given=Y)
    with pytest.warns(DeprecationWarning):
        loc = info.conditional_entropy(X, Y, True)
    assert np.allclose(loc, info.conditional_entropy(X, given=Y, local=True))


def test_the_keyword_form_does_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        info.conditional_entropy(X, given=Y)


def test_the_condition_is_required_once():
    with pytest.raises(TypeError, match="given"):
        info.conditional_entropy(X)
    with pytest.raises(TypeError, match="once"):
        info.conditional_entropy(X, Y, given=Y)


def test_conditional_mutual_info_and_conditional_transfer_entropy():
    x, y, z = [0, 1, 0, 1], [0, 1, 1, 0], [0, 0, 1, 1]
    assert info.conditional_mutual_info(x, y, given=z) == pytest.approx(1.0)
    assert info.mutual_info(x, y) == pytest.approx(0.0, abs=1e-12)
    src, dst = [0, 1, 1, 0, 1, 0, 0, 1], [0, 0, 1, 1, 0, 1, 0, 0]
    te = info.transfer_entropy(src, dst, 1)
    assert info.transfer_entropy(src, dst, 1, given=src) == pytest.approx(0.0, abs=1e-12)
    loc = info.transfer_entropy(src, dst, 1, local=True, given=[0] * 8)
    assert loc.mean() == pytest.approx(te, abs=1e-12)  # a constant condition changes nothing


@pytest.mark.parametrize(
    "module",
    [
        "entrobot.info",
        "entrobot.compat.pyinform.activeinfo",
        "entrobot.compat.pyinform.blockentropy",
        "entrobot.compat.pyinform.conditionalentropy",
        "entrobot.compat.pyinform.dist",
        "entrobot.compat.pyinform.entropyrate",
        "entrobot.compat.pyinform.mutualinfo",
        "entrobot.compat.pyinform.relativeentropy",
        "entrobot.compat.pyinform.shannon",
        "entrobot.compat.pyinform.transferentropy",
        "entrobot.compat.pyinform.utils.binning",
        "entrobot.compat.pyinform.utils.coalesce",
        "entrobot.compat.pyinform.utils.encoding",
    ],
)
def test_worked_examples(module):
    m = importlib.import_module(module)
    failed, attempted = doctest.testmod(m, optionflags=doctest.ELLIPSIS)
    assert attempted > 0 and failed == 0
