"""BOLeRo's ``bolero.datasets``: demonstrations for imitation (``make_minimum_jerk``)."""

from .minimum_jerk import make_minimum_jerk

__all__ = ["make_minimum_jerk"]
