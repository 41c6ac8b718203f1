"""Learning problems (environments) of bolero_core."""

from .base import ContextualEnvironment, Environment

__all__ = ["Environment", "ContextualEnvironment"]
