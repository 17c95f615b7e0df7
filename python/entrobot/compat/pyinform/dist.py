"""``Dist``: an empirical distribution (a histogram of event counts), as PyInform's
``pyinform.dist.Dist`` (Inform's ``inform_dist``: 32-bit unsigned counts)."""

from __future__ import annotations

import numpy as np


class Dist:
    """A histogram over the events ``0 … n − 1``.

    ``Dist(n)`` with an integer: ``n`` events, none observed yet. ``Dist(counts)`` with a list or
    1-D array: those counts (copied).

    >>> d = Dist([1, 2, 2, 1])
    >>> d.counts(), d.probability(1)
    (6, 0.3333333333333333)
    """

    def __init__(self, n):
        if isinstance(n, (list, np.ndarray)):
            xs = np.array(n, dtype=np.uint32)
            if xs.ndim != 1:
                raise ValueError("support is multi-dimenstional")
            elif xs.size == 0:
                raise ValueError("support is empty")
            self._histogram = xs
        else:
            if n <= 0:
                raise ValueError("support is zero")
            self._histogram = np.zeros(n, dtype=np.uint32)

    def __len__(self):
        """The size of the support."""
        return int(self._histogram.size)

    def resize(self, n):
        """Resizes the support in place: growing adds zero counts, shrinking drops the last
        events. ``ValueError`` if ``n`` is not positive."""
        if n <= 0:
            raise ValueError("support is zero")
        h = np.zeros(n, dtype=np.uint32)
        keep = min(n, self._histogram.size)
        h[:keep] = self._histogram[:keep]
        self._histogram = h

    def copy(self):
        """A deep copy."""
        d = Dist(len(self))
        d._histogram[:] = self._histogram
        return d

    def counts(self):
        """The number of observations."""
        return int(self._histogram.sum(dtype=np.uint64) % 2**32)

    def valid(self):
        """Whether the support is not empty and at least one observation was made."""
        return self._histogram.size > 0 and self.counts() > 0

    def _check(self, event):
        if event < 0 or event >= len(self):
            raise IndexError()

    def __getitem__(self, event):
        """The number of observations of ``event`` (``IndexError`` outside the support)."""
        self._check(event)
        return int(self._histogram[event])

    def __setitem__(self, event, value):
        """Sets the count of ``event``; a negative ``value`` sets 0."""
        self._check(event)
        self._histogram[event] = max(0, value) % 2**32

    def tick(self, event):
        """Observes ``event`` once; returns its new count."""
        self._check(event)
        self._histogram[event] += np.uint32(1)
        return int(self._histogram[event])

    def probability(self, event):
        """The empirical probability of ``event`` (``ValueError`` if not :meth:`valid`)."""
        if not self.valid():
            raise ValueError("invalid distribution")
        self._check(event)
        return float(self._histogram[event]) / self.counts()

    def dump(self):
        """The empirical probability of every event, as an array."""
        if not self.valid():
            raise ValueError("invalid distribution")
        return self._histogram.astype(np.float64) / self.counts()
