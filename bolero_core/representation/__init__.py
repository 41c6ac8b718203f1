"""Behaviour representations of bolero_core."""

from .base import Behavior, BehaviorTemplate, BlackBoxBehavior

__all__ = ["Behavior", "BlackBoxBehavior", "BehaviorTemplate"]
