"""PyInform's API on entrobot's Rust core: port PyInform code by changing the import prefix
only (``from pyinform.blockentropy import block_entropy`` →
``from entrobot.compat.pyinform.blockentropy import block_entropy``).

It mirrors PyInform's master branch (v0.2.0-2-g832d8f2, over Inform 1.0.1): module layout,
names, signatures, defaults, return shapes, argument orders (``conditional_entropy(xs, ys)`` is
``H(ys | xs)``, as in PyInform), :class:`~entrobot.compat.pyinform.error.InformError` where
Inform sets an error code and ``ValueError`` where PyInform raises it. Values are in bits and
come from the Rust crate ``entrobot-info``; ``Dist`` and ``utils`` are plain numpy.

One deliberate difference: Inform 1.0.1's *local* conditional transfer entropy reads the
condition of an ensemble with a wrong index (the global value was fixed in 1.0.1, the local
one was not); here local and global values agree for ensembles too.
"""

from . import shannon, utils
from .activeinfo import active_info
from .blockentropy import block_entropy
from .conditionalentropy import conditional_entropy
from .dist import Dist
from .entropyrate import entropy_rate
from .error import InformError
from .mutualinfo import mutual_info
from .relativeentropy import relative_entropy
from .transferentropy import transfer_entropy

__all__ = [
    "Dist",
    "InformError",
    "active_info",
    "block_entropy",
    "conditional_entropy",
    "entropy_rate",
    "mutual_info",
    "relative_entropy",
    "shannon",
    "transfer_entropy",
    "utils",
]
