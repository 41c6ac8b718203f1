"""The C library's math functions on arrays, and c_bagel's median, for exact agreement.

c_bagel calls the C library (``sin``, ``tanh``, ``exp``, ...) on every value. Python's
:mod:`math` calls the same functions, so the single-instance code agrees with c_bagel bit for
bit. numpy brings its own implementations of some of them (``np.tanh`` differs from the C
library's in the last bit for about a quarter of all inputs here, and on CPUs with AVX-512
other functions may too), and in a chaotic loop one ulp grows. So every back-end computes
sin, cos, tan, asin, acos, tanh, atan2 and exp through :mod:`math`, element by element
(:func:`elementwise`): a few microseconds per node for a batch of a hundred.
``numpy.float_power`` runs the C library's ``pow``; ``+ - * /``, ``sqrt``, ``fabs`` and
``fmod`` are exact in any correct implementation.

The MEDIAN merge follows c_bagel's selection algorithm (N. Wirth's ``kth_smallest``), which
decides which of several equal values, -0.0 or +0.0, is the median: the median of (-0.0,
+0.0) is -0.0 in c_bagel, and a DIVIDE after it gives -inf. Only NaN differs on purpose:
c_bagel's selection gives an arbitrary value when an input is NaN (``median(0, nan) = 0``);
bagel gives NaN.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["guard", "exp_c", "elementwise", "VECTOR", "c_median", "median_columns", "into"]

_ERRORS = (ValueError, ZeroDivisionError, OverflowError)


def guard(f: Callable[..., float]) -> Callable[..., float]:
    """``f`` returning NaN where :mod:`math` raises ValueError (outside the domain), as C does."""

    def g(*args):
        try:
            return f(*args)
        except ValueError:
            return math.nan

    return g


def exp_c(x: float) -> float:
    """C's ``exp``: inf on overflow (where :func:`math.exp` raises)."""
    try:
        return math.exp(x)
    except OverflowError:
        return math.inf


def elementwise(fast: Callable[..., float], safe: Callable[..., float]):
    """``f(*arrays)``: ``fast`` (a :mod:`math` function) on every element; where it raises,
    ``safe`` (the C result) on every element instead. Floats in, float out."""

    def apply(*args):
        if not any(isinstance(a, np.ndarray) for a in args):
            return safe(*(float(a) for a in args))
        arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in args))
        flat = [a.ravel().tolist() for a in arrays]
        try:
            values = list(map(fast, *flat))
        except _ERRORS:
            values = list(map(safe, *flat))
        return np.array(values, dtype=float).reshape(arrays[0].shape)

    return apply


#: The C library's functions on arrays (or floats), by name.
VECTOR: dict[str, Callable] = {
    "SIN": elementwise(math.sin, guard(math.sin)),
    "COS": elementwise(math.cos, guard(math.cos)),
    "TAN": elementwise(math.tan, guard(math.tan)),
    "ASIN": elementwise(math.asin, guard(math.asin)),
    "ACOS": elementwise(math.acos, guard(math.acos)),
    "TANH": elementwise(math.tanh, math.tanh),
    "ATAN2": elementwise(math.atan2, math.atan2),
    "EXP": elementwise(math.exp, exp_c),
}


def into(f: Callable):
    """``g(*args, out)``: ``out[...] = f(*args)`` (the calling convention of a numpy ufunc
    with ``out``, for the batched code)."""

    def g(*args):
        *xs, out = args
        out[...] = f(*xs)
        return out

    return g


def _select(a: list[float], k: int) -> float:
    """The ``k``-th smallest of ``a`` by Wirth's selection (reorders ``a`` in place)."""
    lo, hi = 0, len(a) - 1
    while lo < hi:
        x = a[k]
        i, j = lo, hi
        while True:
            while a[i] < x:
                i += 1
            while x < a[j]:
                j -= 1
            if i <= j:
                a[i], a[j] = a[j], a[i]
                i += 1
                j -= 1
            if i > j:
                break
        if j < k:
            lo = i
        if k < i:
            hi = j
    return a[k]


def c_median(values: Sequence[float]) -> float:
    """Median of the MEDIAN merge: c_bagel's result for any values without NaN, NaN else.

    For an even count it is the mean of the two middle values, selected one after the other
    on the same (reordered) array, as c_bagel does.
    """
    a = [float(v) for v in values]
    if any(v != v for v in a):
        return math.nan
    n = len(a)
    x = _select(a, n // 2)
    if n % 2 == 0:
        x = (x + _select(a, n // 2 - 1)) / 2.0
    return x


def median_columns(stacked: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """:func:`c_median` of every column of ``stacked`` (shape (n, m)), shape (m,).

    numpy's median gives the same number wherever it is not zero (and NaN where a column
    holds one); only a zero result needs c_bagel's selection to get its sign.
    """
    with np.errstate(all="ignore"):
        result = np.median(stacked, axis=0, out=out)
    zero = np.flatnonzero(result == 0.0)
    for c in zero.tolist():
        result.flat[c] = c_median(stacked.reshape(stacked.shape[0], -1)[:, c].tolist())
    return result
