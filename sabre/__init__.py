"""sabre: SABRE-style evolution of BAGEL graph structure and parameters, on DEAP.

Evolve a graph against any batch evaluator::

    from bolero_core.evaluation import InProcessEvaluator
    from sabre import Sabre, load_config

    sabre = Sabre(load_config("sabre.yml"))            # initial_graph from the config
    best = sabre.run(InProcessEvaluator(task))        # task(graph, seed) -> EvaluationResult
    bagel.save_graph(best.graph, "best.yml")           # plain BAGEL YAML

An application joins the loop through hooks (:mod:`sabre.hooks`: records, checkpoints,
progress, stop criteria of its own). See ``docs/sabre.md`` for the configuration keys,
the operators and checkpoints.
"""

from .algorithm import Sabre, evaluation_seed, generation_seed
from .config import SabreConfig, config_from_dict, config_to_dict, load_config
from .errors import CheckpointError, SabreConfigError, SabreError
from .genome import FitnessMin, Genome
from .hooks import CheckpointWriter, GenerationReport, RunHook, stop_message
from .innovation import InnovationRegistry

__all__ = [
    "CheckpointError",
    "CheckpointWriter",
    "FitnessMin",
    "GenerationReport",
    "Genome",
    "InnovationRegistry",
    "RunHook",
    "Sabre",
    "SabreBehaviorSearch",
    "SabreConfig",
    "SabreConfigError",
    "SabreError",
    "config_from_dict",
    "config_to_dict",
    "default_config_path",
    "evaluation_seed",
    "generation_seed",
    "load_config",
    "stop_message",
]


def __getattr__(name: str):
    # the behaviour search pulls in bolero_core's interfaces; import it on demand
    if name in ("SabreBehaviorSearch", "default_config_path"):
        from . import behavior_search

        return getattr(behavior_search, name)
    raise AttributeError(f"module 'sabre' has no attribute {name!r}")
