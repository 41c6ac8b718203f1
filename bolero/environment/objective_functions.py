"""BOLeRo's ``bolero.environment.objective_functions``: the environment and the 24 BBOB functions.

BOLeRo keeps the function classes in this module; ours live in
:mod:`bolero_core.environment.bbob` and are the same classes here.
"""

from bolero_core.environment.bbob import *  # noqa: F403  (BOLeRo's module holds them all)
from bolero_core.environment.bbob import __all__ as _bbob_names
from bolero_core.environment.objective_functions import ObjectiveFunction, make_function

__all__ = ["ObjectiveFunction", "make_function", *_bbob_names]
