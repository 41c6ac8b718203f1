"""Policy-search optimizers of bolero_core."""

from .base import BatchOptimizerMixin, ContextualOptimizer, Optimizer

__all__ = ["Optimizer", "ContextualOptimizer", "BatchOptimizerMixin"]
