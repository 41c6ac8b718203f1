"""The node and merge types of BAGEL (DESIGN.md section 3) and their port counts."""

from __future__ import annotations

from types import MappingProxyType

__all__ = [
    "NODE_TYPES",
    "MERGE_TYPES",
    "ATOMIC_TYPES",
    "FUNCTION_TYPES",
    "EPSILON",
    "SIGMOID_SLOPE",
]

#: Tolerance of ``==0`` and of WEIGHTED_SUM's weight sum (c_bagel's ``bg_EPSILON``).
EPSILON = 1e-6
#: Slope of FSIGMOID, ``1 / (1 + exp(-SLOPE * x))`` (as in rtNEAT and c_bagel).
SIGMOID_SLOPE = 4.924273

#: Node type name -> (number of input ports, number of output ports). ``None`` means the
#: count comes from elsewhere: the child graph (SUBGRAPH) or the extern class (EXTERN).
NODE_TYPES: MappingProxyType[str, tuple[int | None, int | None]] = MappingProxyType(
    {
        "INPUT": (1, 1),
        "OUTPUT": (1, 1),
        "PIPE": (1, 1),
        "DIVIDE": (1, 1),
        "SIN": (1, 1),
        "COS": (1, 1),
        "TAN": (1, 1),
        "ASIN": (1, 1),
        "ACOS": (1, 1),
        "TANH": (1, 1),
        "ABS": (1, 1),
        "SQRT": (1, 1),
        "FSIGMOID": (1, 1),
        "ATAN2": (2, 1),
        "POW": (2, 1),
        "MOD": (2, 1),
        ">0": (3, 1),
        "==0": (3, 1),
        "SUBGRAPH": (None, None),
        "EXTERN": (None, None),
    }
)

#: The function nodes (everything but INPUT, OUTPUT, SUBGRAPH and EXTERN).
FUNCTION_TYPES: tuple[str, ...] = tuple(
    t for t in NODE_TYPES if t not in ("INPUT", "OUTPUT", "SUBGRAPH", "EXTERN")
)
#: Types with a fixed number of ports.
ATOMIC_TYPES: tuple[str, ...] = ("INPUT", "OUTPUT", *FUNCTION_TYPES)

#: Merge types of an input port, in c_bagel's order.
MERGE_TYPES: tuple[str, ...] = (
    "SUM",
    "WEIGHTED_SUM",
    "PRODUCT",
    "MIN",
    "MAX",
    "MEDIAN",
    "MEAN",
    "NORM",
)
