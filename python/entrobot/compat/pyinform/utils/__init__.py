"""PyInform's utilities: binning continuous series, coalescing states, encoding state tuples
as integers (plain numpy, following Inform 1.0.1's rules and errors)."""

from .binning import bin_series, series_range
from .coalesce import coalesce_series
from .encoding import decode, encode

__all__ = ["bin_series", "coalesce_series", "decode", "encode", "series_range"]
