"""Behaviour representations of bolero_core.

Movement primitives (DMPs, ProMPs) are built on :mod:`movement_primitives`,
which is imported only when such a behaviour is initialised.
"""

from .base import Behavior, BehaviorTemplate, BlackBoxBehavior
from .baseline import ConstantBehavior, DummyBehavior, RandomBehavior
from .cartesian_dmp_behavior import CartesianDMPBehavior
from .context_transformations import CONTEXT_TRANSFORMATIONS
from .dmp_behavior import DMPBehavior
from .dmp_sequence import DMPSequence
from .graph_behavior import GraphBehavior
from .hierarchical_behavior_template import HierarchicalBehaviorTemplate
from .linear import LinearBehavior
from .open_loop_graph import OpenLoopGraphBehavior
from .promp_behavior import ProMPBehavior
from .scaling import NoScaling, Scaling
from .ul_policies import (
    BoundedScalingPolicy,
    ConstantGaussianPolicy,
    ContextTransformationPolicy,
    LinearGaussianPolicy,
    UpperLevelPolicy,
)

__all__ = [
    "Behavior",
    "BlackBoxBehavior",
    "BehaviorTemplate",
    "ConstantBehavior",
    "DummyBehavior",
    "RandomBehavior",
    "LinearBehavior",
    "DMPBehavior",
    "CartesianDMPBehavior",
    "DMPSequence",
    "ProMPBehavior",
    "GraphBehavior",
    "OpenLoopGraphBehavior",
    "HierarchicalBehaviorTemplate",
    "UpperLevelPolicy",
    "ConstantGaussianPolicy",
    "LinearGaussianPolicy",
    "ContextTransformationPolicy",
    "BoundedScalingPolicy",
    "CONTEXT_TRANSFORMATIONS",
    "Scaling",
    "NoScaling",
]
