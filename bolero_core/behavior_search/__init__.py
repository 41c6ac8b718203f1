"""Behaviour searches of bolero_core."""

from .base import BehaviorSearch, ContextualBehaviorSearch, PickleResultsMixin

__all__ = ["BehaviorSearch", "ContextualBehaviorSearch", "PickleResultsMixin"]
