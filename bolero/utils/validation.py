"""BOLeRo's ``bolero.utils.validation``: input checks with BOLeRo's signatures and results.

``check_feedback`` and ``check_context`` are :mod:`bolero_core.optimizer.validation`'s
checks (``check_feedback`` returns the rewards unless ``compute_sum=True``, as
BOLeRo's does). ``check_random_state`` returns a legacy
:class:`numpy.random.RandomState`, as BOLeRo's does, because BOLeRo scripts call
its methods (``randn``, ``rand``); every bolero_core component accepts it as
a seed.
"""

from __future__ import annotations

import numbers

import numpy as np

from bolero_core.optimizer import validation as _core

__all__ = ["check_random_state", "check_feedback", "check_context"]


def check_random_state(seed) -> np.random.RandomState:
    """Turn ``seed`` into a :class:`numpy.random.RandomState`.

    Parameters
    ----------
    seed : None, int or RandomState
        ``None`` gives NumPy's global RandomState, an int a new one seeded with it;
        a RandomState is returned as is.

    Raises
    ------
    ValueError
        For anything else.
    """
    if seed is None or seed is np.random:
        return np.random.mtrand._rand  # the global RandomState, as BOLeRo returns it
    if isinstance(seed, numbers.Integral | np.integer):
        return np.random.RandomState(int(seed))
    if isinstance(seed, np.random.RandomState):
        return seed
    raise ValueError(f"{seed!r} cannot be used to seed a numpy.random.RandomState instance")


def check_feedback(feedback, compute_sum: bool = False, check_inf: bool = True,
                   check_nan: bool = True):
    """The rewards as a float array, or their sum with ``compute_sum=True``; see
    :func:`bolero_core.optimizer.validation.check_feedback`."""
    return _core.check_feedback(feedback, compute_sum=compute_sum, check_inf=check_inf,
                                check_nan=check_nan)


def check_context(context, n_context_dims: int | None = None) -> np.ndarray:
    """The context as a float vector; see :func:`bolero_core.optimizer.validation.check_context`."""
    return _core.check_context(context, n_context_dims)
