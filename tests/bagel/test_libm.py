"""bagel.libm: the C library's functions on arrays, c_bagel's median selection."""

from __future__ import annotations

import math

import numpy as np

from bagel import libm


def _bits(x: float) -> str:
    return "nan" if math.isnan(x) else float(x).hex()


def test_median_columns_is_c_median_column_by_column():
    rng = np.random.default_rng(3)
    values = np.array([-0.0, 0.0, -1.0, 1.0, 2.5, math.nan])
    for n in range(1, 7):
        stacked = rng.choice(values, size=(n, 400), p=[0.3, 0.3, 0.1, 0.1, 0.1, 0.1])
        got = libm.median_columns(stacked.copy())
        want = [libm.c_median(stacked[:, c].tolist()) for c in range(400)]
        assert [_bits(x) for x in got] == [_bits(x) for x in want]


def test_c_median_selects_like_c_bagel():
    # c_bagel's results (measured): the order of equal values decides the zero's sign
    assert _bits(libm.c_median([0.0, -0.0])) == _bits(0.0)
    assert _bits(libm.c_median([-0.0, 0.0])) == _bits(-0.0)
    assert libm.c_median([3.0, 1.0, 2.0]) == 2.0 and libm.c_median([4.0, 1.0, 3.0, 2.0]) == 2.5
    assert math.isnan(libm.c_median([0.0, math.nan]))  # c_bagel: 0 (a documented difference)


def test_vector_functions_are_the_c_librarys_and_keep_c_semantics():
    x = np.array([-1.996, 0.5, 3.0, math.inf, -math.inf, math.nan])
    for name, f in (("TANH", math.tanh), ("SIN", math.sin), ("ASIN", math.asin)):
        got = libm.VECTOR[name](x)
        for v, g in zip(x.tolist(), got.tolist(), strict=True):
            try:
                want = f(v)
            except ValueError:
                want = math.nan  # C returns NaN outside the domain
            assert _bits(g) == _bits(want), (name, v)
    assert libm.VECTOR["EXP"](np.array([1000.0])).tolist() == [math.inf]
    assert libm.VECTOR["SIN"](0.5) == math.sin(0.5)  # floats in, float out
    out = np.empty(3)
    libm.batch_function("TANH")(np.array([-1.996, 0.1, 2.0]), out)
    assert [_bits(v) for v in out] == [_bits(math.tanh(v)) for v in (-1.996, 0.1, 2.0)]
