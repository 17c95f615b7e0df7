"""Block entropy ``H(k)`` of the overlapping windows of ``k`` states (PyInform's
``pyinform.blockentropy``)."""

from __future__ import annotations

from ... import _entrobot
from ._core import history_series


def block_entropy(series, k, local=False):
    """Block entropy of ``series`` (1-D, or 2-D: one run per row) with block size ``k``, in
    bits; ``local=True`` gives one value per window, shape ``(n, m − k + 1)``.

    >>> block_entropy([0, 0, 1, 1, 1, 1, 0, 0, 0], k=2)  # doctest: +ELLIPSIS
    1.81127...
    """
    a, n, m, b, k = history_series(series, k, local is True)
    if local is True:
        # Inform's −log2(s/N): −0.0 for a window every window equals, as PyInform.
        return _entrobot.pi_local_block_entropy(a, n, m, b, k).reshape(n, m - k + 1)
    return _entrobot.block_entropy(a.reshape(n, m), k)
