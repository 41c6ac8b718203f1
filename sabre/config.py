"""SABRE configuration: documented keys, defaults, and strict loading from YAML.

The file format (``sabre.yml``, the paper's ``GaussConfig/Sabre.yml``) is a mapping
of the top-level keys of :class:`SabreConfig`, with the sections ``operators``,
``perturbation``, ``structure``, ``speciation``, ``selection``, ``sensors`` (sensor
genes) and ``checkpoint``. Every key is optional; a missing key takes the default documented
on its field (and in ``docs/sabre.md``). An unknown key or a bad value raises
:class:`~sabre.errors.SabreConfigError` naming the file, the line and the key, with
close matches for a misspelt key.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bagel.errors import did_you_mean
from bagel.nodetypes import FUNCTION_TYPES, MERGE_TYPES, NODE_TYPES
from bagel.yamltext import YamlError, load_yaml, read_yaml_file
from bolero_core.errors import brief
from bolero_core.limits import MAX_ADDED_NODES, MAX_KERNELS, MAX_POPULATION_SIZE

from .errors import SabreConfigError

__all__ = [
    "ATOMIC_ARITY",
    "MERGE_TYPES",
    "OperatorRates",
    "PerturbationConfig",
    "EvaluationConfig",
    "EvaluationPerturbations",
    "NicheConfig",
    "StructureConfig",
    "SpeciationConfig",
    "SelectionConfig",
    "CheckpointConfig",
    "SensorConfig",
    "SabreConfig",
    "load_config",
    "config_from_dict",
    "config_to_dict",
]

#: Number of input ports of each function node type that SABRE may insert.
ATOMIC_ARITY: dict[str, int] = {t: NODE_TYPES[t][0] for t in FUNCTION_TYPES}


def _opt(default: Any, doc: str, **check: Any) -> Any:
    """A dataclass field with a default, its documentation and value checks."""
    meta = {"doc": doc, **check}
    if isinstance(default, list | dict):
        return field(default_factory=lambda: type(default)(default), metadata=meta)
    return field(default=default, metadata=meta)


def _rate(default: float, doc: str) -> Any:
    return _opt(default, doc, low=0.0, high=1.0)


# sizes that cannot usefully exceed the population's (bolero_core.limits, docs/config.md)
_POPULATION_LIMIT = {"high": MAX_POPULATION_SIZE, "limit": "MAX_POPULATION_SIZE"}


@dataclass
class OperatorRates:
    """Probability that each variation operator is applied to one offspring.

    The structural operators are drawn independently; in fixed-structure mode
    they are all treated as 0.
    """

    perturb: float = _rate(0.9, "self-adaptive Gaussian perturbation of the parameters")
    add_edge: float = _rate(0.01, "add an edge between two unconnected ports")
    remove_edge: float = _rate(0.01, "remove an edge")
    add_node: float = _rate(0.01, "split an edge with a new node (type from structure.node_types)")
    remove_node: float = _rate(0.01, "remove a hidden atomic node without declared parameters")
    change_node_type: float = _rate(0.01, "change a hidden atomic node's type (same arity)")
    change_merge_type: float = _rate(0.01, "change an input port's merge type")
    add_kernel: float = _rate(0.02, "add a Gaussian kernel to a joint pattern")
    remove_kernel: float = _rate(0.01, "remove a Gaussian kernel from a joint pattern")
    crossover: float = _rate(0.5, "offspring made by innovation-aligned crossover of two parents")
    add_sensor: float = _rate(
        0.0, "feed an observation into a pattern port through a gain (sensors section)")
    remove_sensor: float = _rate(0.0, "remove a sensor gene SABRE added")


@dataclass
class PerturbationConfig:
    """Self-adaptive Gaussian perturbation (an evolution-strategy mutation).

    Step sizes are relative to each parameter's range ``upper - lower``.
    """

    indpb: float = _rate(1.0, "probability that each parameter is perturbed")
    sigma_init: float = _opt(0.1, "initial step size, fraction of the range", low=0.0, strict=True)
    sigma_min: float = _opt(2e-3, "smallest step size, fraction of the range", low=0.0, strict=True)
    sigma_max: float = _opt(0.5, "largest step size, fraction of the range", low=0.0, strict=True)
    tau_global: float | None = _opt(
        None, "global learning rate of the step sizes; null: 1/sqrt(2 n)", low=0.0)
    tau_local: float | None = _opt(
        None, "per-parameter learning rate; null: 1/sqrt(2 sqrt(n))", low=0.0)
    unbounded_range: float = _opt(
        2.0, "range assumed for a parameter with an infinite bound", low=0.0, strict=True)
    boundary: str = _opt("reflect", "how a step past a bound is handled",
                         choices=("reflect", "clip"))


@dataclass
class StructureConfig:
    """What the structural operators may build."""

    node_types: list[str] = _opt(
        ["PIPE", "SIN", "TANH", "FSIGMOID", "ABS"],
        "atomic types that add_node and change_node_type may use", choices=tuple(ATOMIC_ARITY))
    merge_types: list[str] = _opt(
        ["SUM", "PRODUCT", "MIN", "MAX", "MEAN", "WEIGHTED_SUM"],
        "merge types that change_merge_type may use", choices=MERGE_TYPES)
    weight_bounds: list[float] = _opt(
        [-5.0, 5.0], "bounds of the weights of edges SABRE adds", pair=True)
    bias_bounds: list[float] = _opt(
        [-5.0, 5.0], "bounds of the biases of nodes SABRE adds", pair=True)
    new_weight_std: float = _opt(
        1.0, "standard deviation of a new edge's weight (clipped to weight_bounds)", low=0.0)
    protect_initial: bool = _opt(
        True, "remove/retype operators only touch genes SABRE added, not the initial graph's")
    allow_recurrent: bool = _opt(True, "add_edge may close cycles (unit delays) and self-loops")
    max_added_nodes: int = _opt(32, "cap on the hidden nodes SABRE adds to one genome", low=0,
                                high=MAX_ADDED_NODES, limit="MAX_ADDED_NODES")
    kernel_amplitude: list[float] = _opt(
        [-0.1, 0.1], "range a new kernel's amplitude is drawn from", pair=True)
    kernel_width: list[float] = _opt(
        [0.03, 0.15], "range a new kernel's left and right widths are drawn from", pair=True)
    min_kernels: int = _opt(1, "remove_kernel keeps at least this many kernels per joint", low=0,
                            high=MAX_KERNELS, limit="MAX_KERNELS")
    max_kernels: int = _opt(6, "add_kernel adds up to this many kernels per joint", low=1,
                            high=MAX_KERNELS, limit="MAX_KERNELS")


@dataclass
class SpeciationConfig:
    """Compatibility distance, dynamic threshold, stagnation.

    The distance of two genomes is
    ``structure_coefficient * n_unmatched / n_genes
    + type_coefficient * n_retyped / n_matched_nodes
    + parameter_coefficient * mean |delta p| / range`` over matching genes.
    """

    target_species: int = _opt(4, "number of species the threshold is adapted to", low=1,
                               **_POPULATION_LIMIT)
    threshold: float = _opt(0.5, "initial compatibility threshold", low=0.0, strict=True)
    threshold_step: float = _opt(0.05, "change of the threshold per generation", low=0.0)
    threshold_min: float = _opt(0.01, "smallest threshold", low=0.0, strict=True)
    structure_coefficient: float = _opt(1.0, "weight of unmatched genes", low=0.0)
    type_coefficient: float = _opt(0.5, "weight of node/merge type differences", low=0.0)
    parameter_coefficient: float = _opt(0.5, "weight of parameter differences", low=0.0)
    max_stagnation: int = _opt(
        15, "generations without improvement after which a species is removed", low=1)
    species_elitism: int = _opt(1, "best species protected from stagnation removal", low=0,
                                **_POPULATION_LIMIT)


@dataclass
class SelectionConfig:
    """Reproduction within a species. Fitness is minimised."""

    elitism: int = _opt(2, "best members of each species copied unchanged", low=0,
                        **_POPULATION_LIMIT)
    tournament_size: int = _opt(3, "tournament size for parent selection", low=1,
                                **_POPULATION_LIMIT)
    survival_threshold: float = _opt(
        0.2, "fraction of each species (the best) allowed to reproduce", low=0.0, high=1.0,
        strict=True)
    min_species_size: int = _opt(2, "fewest offspring a surviving species gets", low=1,
                                 **_POPULATION_LIMIT)
    reevaluate_elites: bool = _opt(False, "evaluate elites again (for noisy fitness)")


@dataclass
class SensorConfig:
    """What add_sensor may wire: observations, target ports and the gain stage's bounds.

    A sensor gene is ``observation -> gain node -> target port`` (docs/sabre.md, Sensor
    genes); ports are written ``node.port`` and matched with shell patterns (``fnmatch``).
    """

    observations: list[str] = _opt(
        ["roll", "pitch", "yaw", "roll_rate", "pitch_rate", "yaw_rate"],
        "observations (INPUT node names, as the environment names them) a sensor may read")
    targets: list[str] = _opt(
        ["*.in1"], "patterns of the ports (node.port) any observation may feed")
    observation_targets: dict[str, list[str]] = _opt(
        {}, "per observation, patterns that replace targets for it")
    gain_bounds: list[float] = _opt(
        [-1.0, 1.0], "bounds of a sensor's gain (the weight of the observation's edge)",
        pair=True)
    bias_bounds: list[float] = _opt(
        [-0.5, 0.5], "bounds of the gain node's bias (offsets the observation)", pair=True)
    new_gain_std: float = _opt(
        0.1, "standard deviation of a new sensor's gain (clipped to gain_bounds)", low=0.0)
    filter: bool = _opt(False, "new sensors get a low-pass filter (a self-loop on the gain node)")
    pole_bounds: list[float] = _opt(
        [0.0, 0.95], "bounds of the filter's pole (the self-loop's weight), within [0, 1)",
        pair=True)
    saturation: bool = _opt(False, "new sensors get a TANH saturation before the target")
    output_bounds: list[float] = _opt(
        [-0.5, 0.5], "bounds of the saturation's output weight (the most it adds)", pair=True)
    max_sensors: int = _opt(8, "cap on the sensor genes of one genome", low=0,
                            high=MAX_ADDED_NODES, limit="MAX_ADDED_NODES")


@dataclass
class CheckpointConfig:
    """Atomic checkpoints of the whole run state."""

    path: str | None = _opt(None, "checkpoint file; null: no checkpoints")
    every: int = _opt(1, "write a checkpoint every this many generations", low=1)


@dataclass
class EvaluationPerturbations:
    """What each episode of a noisy evaluation draws anew (locomotion)."""

    start_pose_noise: float | None = _opt(
        None, "std of the start joint angles (rad); null: the environment's StartPoseNoise",
        low=0.0)
    friction_spread: float = _opt(
        0.0, "ground friction times 1 + u, u uniform in [-spread, spread]", low=0.0, high=0.99)
    torso_mass_spread: float = _opt(
        0.0, "torso mass and inertia times 1 + u, u uniform in [-spread, spread]", low=0.0,
        high=0.99)


@dataclass
class EvaluationConfig:
    """Noise-aware evaluation: K perturbed episodes with common random numbers."""

    episodes: int = _opt(1, "episodes per evaluation (K)", low=1, high=1000)
    aggregate: str = _opt("mean", "fitness of the K episodes: mean or median",
                          choices=("mean", "median"))
    perturbations: EvaluationPerturbations = field(default_factory=EvaluationPerturbations)

    @property
    def noisy(self) -> bool:
        """True when the episodes are drawn (then a generation shares its seed)."""
        p = self.perturbations
        return (self.episodes > 1 or bool(p.start_pose_noise) or p.friction_spread > 0
                or p.torso_mass_spread > 0)


@dataclass
class NicheConfig:
    """The ``cma_niches`` search: CMA-ES inside niches of one structure (sabre.niches)."""

    max_niches: int = _opt(2, "niches at a time (a structural mutation founds a new one)",
                           low=1, **_POPULATION_LIMIT)
    popsize: int | None = _opt(
        None, "samples per niche and generation; null: population_size // max_niches",
        low=2, **_POPULATION_LIMIT)
    trial_generations: int = _opt(
        5, "generations a niche runs before it is compared with the best one", low=1)
    trial_popsize: int | None = _opt(
        None, "samples per generation of a niche on trial (a new structure); the best niche "
        "gets the rest of population_size; null: every niche gets popsize", low=2,
        **_POPULATION_LIMIT)
    diagonal: bool = _opt(True, "separable CMA-ES (a diagonal covariance); false: full")
    active: bool = _opt(True, "active CMA-ES (pycma's CMA_active: also a negative update from "
                        "the worst samples); false: positive updates only")
    new_parameter_sigma: float | None = _opt(
        None, "initial step of a parameter a structural mutation adds (a sensor gene's gain, a "
        "new edge's weight), fraction of its range; null: the founding niche's step size",
        low=0.0, strict=True, high=1.0)


@dataclass
class SabreConfig:
    """All settings of a SABRE run (see ``docs/sabre.md``)."""

    seed: int = _opt(0, "seed of every random choice and every evaluation seed", low=0)
    population_size: int = _opt(100, "individuals per generation", low=2, **_POPULATION_LIMIT)
    max_evaluations: int | None = _opt(10000, "stop after this many evaluations", low=1)
    max_generations: int | None = _opt(None, "stop after this many generations", low=1)
    target_fitness: float | None = _opt(None, "stop once the best fitness is at most this")
    max_stagnant_generations: int | None = _opt(None, "stop after this many generations without a lower best fitness", low=1)
    initial_graph: str | None = _opt(
        None, "graph file to start from (relative to the config file, then graphs_dir())")
    fixed_structure: bool = _opt(False, "mutate parameters only (for comparison with CMA-ES)")
    initial_population: str = _opt(
        "perturb", "perturb: initial graph plus one perturbation; uniform: uniform in bounds",
        choices=("perturb", "uniform"))
    recombination: str = _opt(
        "intermediate", "crossover of matching parameters: mean of the parents (intermediate) "
        "or either parent's value (discrete)", choices=("intermediate", "discrete"))
    hall_of_fame_size: int = _opt(10, "best distinct individuals kept", low=1,
                                  **_POPULATION_LIMIT)
    search: str = _opt(
        "ga", "ga: the elitist genetic search; cma_niches: CMA-ES inside structure niches",
        choices=("ga", "cma_niches"))
    operators: OperatorRates = field(default_factory=OperatorRates)
    perturbation: PerturbationConfig = field(default_factory=PerturbationConfig)
    structure: StructureConfig = field(default_factory=StructureConfig)
    speciation: SpeciationConfig = field(default_factory=SpeciationConfig)
    selection: SelectionConfig = field(default_factory=SelectionConfig)
    checkpoint: CheckpointConfig = field(default_factory=CheckpointConfig)
    evaluation: EvaluationConfig = field(default_factory=EvaluationConfig)
    niches: NicheConfig = field(default_factory=NicheConfig)
    sensors: SensorConfig = field(default_factory=SensorConfig)
    source: str | None = field(default=None, metadata={"internal": True})

    def __post_init__(self) -> None:
        _cross_check(self)


def _cross_check(cfg: SabreConfig) -> None:
    p = cfg.perturbation
    if p.sigma_min > p.sigma_max:
        raise SabreConfigError(f"sigma_min {p.sigma_min} exceeds sigma_max {p.sigma_max}",
                               key="perturbation.sigma_min", file=cfg.source)
    s = cfg.structure
    if s.min_kernels > s.max_kernels:
        raise SabreConfigError(f"min_kernels {s.min_kernels} exceeds max_kernels {s.max_kernels}",
                               key="structure.min_kernels", file=cfg.source)
    _check_sensors(cfg)
    n = cfg.niches
    if (cfg.search == "cma_niches" and not cfg.fixed_structure and n.popsize is None
            and cfg.population_size // n.max_niches < 2):
        raise SabreConfigError(f"population_size {cfg.population_size} gives fewer than 2 "
                               f"samples to each of {n.max_niches} niches",
                               key="niches.max_niches", file=cfg.source)
    if (cfg.search == "cma_niches" and not cfg.fixed_structure and n.trial_popsize is not None
            and cfg.population_size - n.trial_popsize * (n.max_niches - 1) < 2):
        raise SabreConfigError(f"population_size {cfg.population_size} leaves fewer than 2 "
                               f"samples to the best niche beside {n.max_niches - 1} trial "
                               f"niches of {n.trial_popsize}", key="niches.trial_popsize",
                               file=cfg.source)
    if cfg.max_evaluations is None and cfg.max_generations is None and cfg.target_fitness is None:
        raise SabreConfigError("the run has no stop criterion: set max_evaluations, "
                               "max_generations or target_fitness", key="max_evaluations",
                               file=cfg.source)


def _check_sensors(cfg: SabreConfig) -> None:
    """The sensors section's checks beyond single values (names, the per-observation map)."""
    s = cfg.sensors

    def fail(msg: str, key: str) -> typing.NoReturn:
        raise SabreConfigError(msg, key=f"sensors.{key}", file=cfg.source)

    if len(set(s.observations)) != len(s.observations):
        dup = next(o for o in s.observations if s.observations.count(o) > 1)
        fail(f"observation {dup!r} is listed twice", "observations")
    for key in ("gain_bounds", "bias_bounds", "pole_bounds", "output_bounds"):
        lo, hi = getattr(s, key)
        if not lo < hi:
            fail(f"lower {lo} must be below upper {hi}", key)
    if not (0.0 <= s.pole_bounds[0] and s.pole_bounds[1] < 1.0):
        fail(f"a stable filter's pole lies in [0, 1), got {s.pole_bounds}", "pole_bounds")
    if not isinstance(s.observation_targets, dict):
        fail(f"expected a mapping of observation to a list of port patterns, got "
             f"{brief(s.observation_targets)}", "observation_targets")
    for name, patterns in s.observation_targets.items():
        if name not in s.observations:
            fail(f"{brief(name)} is not in sensors.observations"
                 f"{did_you_mean(str(name), s.observations)}", f"observation_targets.{name}")
        if (not isinstance(patterns, list) or not patterns
                or not all(isinstance(p, str) and p for p in patterns)):
            fail(f"expected a non-empty list of port patterns (node.port), got {brief(patterns)}",
                 f"observation_targets.{name}")
    for key, patterns in [("targets", s.targets), *(
            (f"observation_targets.{k}", v) for k, v in s.observation_targets.items())]:
        for pattern in patterns:
            if "." not in pattern:
                fail(f"port pattern {pattern!r} has no '.': write node.port "
                     "(e.g. '*_hip_yaw.in1')", key)


# --- loading ----------------------------------------------------------------------------------

#: Line of a key that came from the caller's overrides, not from the file: its error names
#: no file, and the caller (who knows where the override was written) adds file and line.
OVERRIDDEN = 0


def _fail(msg: str, key: str, file: str | None, lines: dict[str, int]) -> typing.NoReturn:
    probe = key
    while True:
        line = lines.get(probe)
        if line == OVERRIDDEN:
            raise SabreConfigError(msg, key=key)
        if line is not None or "." not in probe:
            raise SabreConfigError(msg, key=key, file=file, line=line)
        probe = probe.rsplit(".", 1)[0]


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _coerce(value: Any, hint: Any, meta: dict, key: str, file: str | None,
            lines: dict[str, int]) -> Any:
    """Check one value against its type hint and metadata; return the coerced value."""
    if isinstance(hint, types.UnionType) or typing.get_origin(hint) is typing.Union:
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if value is None:
            return None
        hint = args[0]
    if value is None:
        _fail("must not be null", key, file, lines)
    origin = typing.get_origin(hint)
    if hint is bool:
        if not isinstance(value, bool):
            _fail(f"expected true or false, got {brief(value)}", key, file, lines)
        return value
    if hint is int:
        if isinstance(value, bool) or not (isinstance(value, int) or
                                           (isinstance(value, float) and value.is_integer())):
            _fail(f"expected an integer, got {brief(value)}", key, file, lines)
        value = int(value)
    elif hint is float:
        if not _is_number(value):
            _fail(f"expected a number, got {brief(value)}", key, file, lines)
        value = float(value)
        if not math.isfinite(value):
            _fail(f"must be a finite number, got {value!r}", key, file, lines)
    elif hint is str:
        if not isinstance(value, str):
            _fail(f"expected a string, got {brief(value)}", key, file, lines)
        choices = meta.get("choices")
        if choices and value not in choices:
            _fail(f"{brief(value)} is not one of {list(choices)}{did_you_mean(value, choices)}",
                  key, file, lines)
        return value
    elif origin is list:
        (item,) = typing.get_args(hint)
        if not isinstance(value, list):
            _fail(f"expected a list, got {brief(value)}", key, file, lines)
        if item is str:
            choices = meta.get("choices", ())
            for v in value:
                if not isinstance(v, str) or (choices and v not in choices):
                    _fail(f"{brief(v)} is not one of {list(choices)}"
                          f"{did_you_mean(str(v), choices)}",
                          key, file, lines)
            if not value:
                _fail("must not be empty", key, file, lines)
            return list(value)
        if meta.get("pair"):
            if (len(value) != 2 or not all(_is_number(v) for v in value)
                    or not all(math.isfinite(v) for v in value)):
                _fail(f"expected finite [lower, upper], got {brief(value)}", key, file, lines)
            lo, hi = float(value[0]), float(value[1])
            if not lo <= hi:
                _fail(f"lower {lo} exceeds upper {hi}", key, file, lines)
            return [lo, hi]
        return list(value)
    low, high = meta.get("low"), meta.get("high")
    if low is not None and (value < low or (meta.get("strict") and value == low)):
        op = ">" if meta.get("strict") else ">="
        _fail(f"must be {op} {low}, got {value!r}", key, file, lines)
    if high is not None and value > high:
        limit = meta.get("limit")
        note = f" (the limit bolero_core.limits.{limit})" if limit else ""
        _fail(f"must be <= {high}{note}, got {value!r}", key, file, lines)
    return value


def _build(cls: type, data: Any, prefix: str, file: str | None, lines: dict[str, int]) -> Any:
    if data is None:
        data = {}
    if not isinstance(data, dict):
        _fail(f"expected a mapping, got {type(data).__name__}", prefix.rstrip(".") or "<root>",
              file, lines)
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if not f.metadata.get("internal")}
    kwargs: dict[str, Any] = {}
    for key, value in data.items():
        path = f"{prefix}{key}"
        if key not in fields:
            _fail(f"unknown key{did_you_mean(str(key), fields)}; known keys: "
                  f"{', '.join(fields)}", path, file, lines)
        hint = hints[key]
        if dataclasses.is_dataclass(hint):
            kwargs[key] = _build(hint, value, path + ".", file, lines)
        else:
            kwargs[key] = _coerce(value, hint, dict(fields[key].metadata), path, file, lines)
    if cls is not SabreConfig:
        return cls(**kwargs)
    kwargs["source"] = file
    try:
        return cls(**kwargs)
    except SabreConfigError as exc:  # a cross-check: name the key's own file and line
        _fail(exc.reason, exc.key or "", file, lines)


def config_from_dict(data: dict | None, file: str | None = None,
                     lines: dict[str, int] | None = None) -> SabreConfig:
    """Build a checked :class:`SabreConfig` from a (possibly partial) mapping.

    Parameters
    ----------
    data : dict or None
        Keys as in ``sabre.yml``; missing keys take their defaults.
    file : str, optional
        File the mapping came from (named in errors; relative ``initial_graph``
        paths are resolved against its folder).
    lines : dict, optional
        Dotted key path to line number, for error messages; :data:`OVERRIDDEN` marks a
        key that did not come from ``file`` (its error then names no file).

    Raises
    ------
    SabreConfigError
        On an unknown key or a bad value.
    """
    return _build(SabreConfig, data, "", file, lines or {})


def load_config(path: str | Path, overrides: dict | None = None) -> SabreConfig:
    """Load ``sabre.yml`` (safe YAML loader) and check every key.

    Parameters
    ----------
    path : str or Path
        The configuration file.
    overrides : dict, optional
        Keys that replace those of the file (sections are merged one level deep). An
        error about one of them names no file (its ``file`` is None): the caller adds
        where the override was written.

    Returns
    -------
    config : SabreConfig

    Raises
    ------
    SabreConfigError
        If the file cannot be read or parsed, is empty, or a key or value is wrong.
    """
    shown = str(path)
    try:
        data, key_lines = load_yaml(read_yaml_file(path, shown=shown), shown)
    except YamlError as exc:  # one loader for every file (bagel.yamltext): safe and bounded
        raise SabreConfigError(exc.problem, file=exc.source, line=exc.line) from None
    if data is None:
        raise SabreConfigError("the SABRE configuration is empty; write {} to take every "
                               "default", file=shown, line=1)
    if not isinstance(data, dict):
        raise SabreConfigError(f"expected a mapping of SABRE keys, got {type(data).__name__}",
                               file=shown, line=1)
    lines = {".".join(str(k) for k in key): line for key, line in key_lines.items()}
    if overrides:
        data = dict(data)
        for key, value in overrides.items():
            if isinstance(value, dict) and isinstance(data.get(key), dict):
                data[key] = {**data[key], **value}
            else:
                data[key] = value
            _mark_overridden(str(key), value, lines)
    return config_from_dict(data, file=shown, lines=lines)


def _mark_overridden(key: str, value: Any, lines: dict[str, int]) -> None:
    """Mark ``key`` and every key under it as not written in the file (:data:`OVERRIDDEN`)."""
    lines[key] = OVERRIDDEN
    if isinstance(value, dict):
        for sub, sub_value in value.items():
            _mark_overridden(f"{key}.{sub}", sub_value, lines)


def config_to_dict(cfg: SabreConfig) -> dict:
    """The configuration as a plain mapping (what ``sabre.yml`` would hold)."""
    out = dataclasses.asdict(cfg)
    out.pop("source", None)
    return out
