"""The node functions and merges with IEEE semantics, on arrays.

These are the reference definitions (DESIGN.md section 3) used by the interpreter; the
compiled back-ends generate code that computes exactly the same operations in the same
order. Values are float64 arrays of shape (n,) (one entry per instance); parameters may be
floats or arrays of the same shape. No NaN guarding: callers run them under
``np.errstate(all="ignore")``. Transcendental functions and the median are those of
:mod:`bagel.libm` (the C library's, c_bagel's selection), so the numbers are c_bagel's.
"""

from __future__ import annotations

import numpy as np

from .libm import VECTOR, median_columns
from .nodetypes import EPSILON, SIGMOID_SLOPE

__all__ = ["merge", "apply_function", "UNARY", "BINARY"]

#: One-input node types and their function (PIPE, DIVIDE, FSIGMOID handled apart).
UNARY = {
    "SIN": VECTOR["SIN"],
    "COS": VECTOR["COS"],
    "TAN": VECTOR["TAN"],
    "ASIN": VECTOR["ASIN"],
    "ACOS": VECTOR["ACOS"],
    "TANH": VECTOR["TANH"],
    "ABS": np.fabs,
    "SQRT": np.sqrt,
}
#: Two-input node types and their function (``float_power`` runs the C library's pow).
BINARY = {"ATAN2": VECTOR["ATAN2"], "POW": np.float_power, "MOD": np.fmod}


def merge(kind: str, bias, default, values: list, weights: list) -> np.ndarray:
    """Merge the edge values of one input port, exactly as c_bagel does.

    Parameters
    ----------
    kind : str
        Merge type.
    bias, default : float or array, shape (n,)
        The port's bias and default.
    values : list of arrays, shape (n,)
        Values the incoming edges carry, in edge-list order.
    weights : list of float or arrays, shape (n,)
        Their weights.

    Returns
    -------
    merged : array, shape (n,) (or a scalar if every argument is)
    """
    es = [v * w for v, w in zip(values, weights, strict=True)]
    if kind == "SUM":
        out = bias
        if not es:
            return out + default
        for e in es:
            out = out + e
        return out
    if kind == "WEIGHTED_SUM":
        if not es:
            total, sum_w = 0.0 + default, 1.0
        else:
            total, sum_w = 0.0, 0.0
            for e, w in zip(es, weights, strict=True):
                total = total + e
                sum_w = sum_w + np.fabs(w)
        return np.where(sum_w > EPSILON, total / sum_w + bias, bias)
    if kind == "PRODUCT":
        out = bias
        if not es:
            return out * default
        for e in es:
            out = out * e
        return out
    if kind in ("MIN", "MAX"):
        out = bias
        better = np.less if kind == "MIN" else np.greater
        for e in es or [default]:
            # c_bagel: `if (e < value) value = e;` so a NaN never replaces and a NaN bias stays
            out = np.where(better(e, out), e, out)
        return out
    if kind == "MEDIAN":
        if not es:
            return default + bias
        stacked = np.stack(np.broadcast_arrays(*(np.asarray(e, dtype=float) for e in es)))
        return median_columns(stacked) + bias
    if kind == "MEAN":
        if not es:
            return (0.0 + default) / 1.0 + bias
        total = 0.0
        for e in es:
            total = total + e
        return total / len(es) + bias
    if kind == "NORM":
        out = bias * bias
        if not es:
            out = out + default * default
        for e in es:
            out = out + e * e
        return np.sqrt(out)
    raise ValueError(f"unknown merge type {kind!r}")


def apply_function(kind: str, args: list[np.ndarray]) -> np.ndarray:
    """Compute the output of a function node from its merged inputs.

    Parameters
    ----------
    kind : str
        Node type (a function type, or INPUT / OUTPUT which pass the value through).
    args : list of arrays, shape (n,)
        Merged input values, one per input port.

    Returns
    -------
    out : array, shape (n,)
    """
    if kind in ("PIPE", "INPUT", "OUTPUT"):
        return args[0]
    if kind == "DIVIDE":
        return 1.0 / args[0]
    if kind == "FSIGMOID":
        return 1.0 / (1.0 + VECTOR["EXP"](-(SIGMOID_SLOPE * args[0])))
    if kind in UNARY:
        return UNARY[kind](args[0])
    if kind in BINARY:
        return BINARY[kind](args[0], args[1])
    if kind == ">0":
        return np.where(args[0] > 0.0, args[1], args[2])
    if kind == "==0":
        return np.where(np.fabs(args[0]) < EPSILON, args[1], args[2])
    raise ValueError(f"not a function node type: {kind!r}")
