"""SABRE configuration: defaults, the shipped files, and errors naming file, line and key."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import yaml

from sabre import SabreConfig, SabreConfigError, config_from_dict, config_to_dict, load_config
from sabre.behavior_search import default_config_path
from sabre.graphs import resolve_graph_path

ROOT = Path(__file__).resolve().parents[2]


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "sabre.yml"
    path.write_text(text)
    return path


def test_every_key_has_a_default_and_a_documentation_string():
    cfg = SabreConfig()
    for section in [cfg] + [getattr(cfg, f.name) for f in dataclasses.fields(cfg)
                            if dataclasses.is_dataclass(getattr(cfg, f.name))]:
        for f in dataclasses.fields(section):
            if f.metadata.get("internal") or dataclasses.is_dataclass(getattr(section, f.name)):
                continue
            assert f.metadata.get("doc"), f"{type(section).__name__}.{f.name} is undocumented"


def test_shipped_default_lists_every_key_and_matches_the_locomotion_example():
    shipped = default_config_path()
    data = yaml.safe_load(shipped.read_text())
    defaults = config_to_dict(SabreConfig())
    for key, value in defaults.items():
        assert key in data, key
        if isinstance(value, dict):
            assert set(data[key]) == set(value), key
    assert shipped.read_text() == (ROOT / "examples/locomotion/sabre.yml").read_text()
    cfg = load_config(shipped)
    assert cfg.initial_graph == "easy4_cpg.yml"
    assert resolve_graph_path(cfg.initial_graph, cfg.source).is_file()


def test_documentation_lists_every_key():
    text = (ROOT / "docs/sabre.md").read_text()
    for key, value in config_to_dict(SabreConfig()).items():
        names = [key] + (list(value) if isinstance(value, dict) else [])
        for name in names:
            assert f"`{name}`" in text, name


def test_partial_file_keeps_defaults_and_overrides_merge(tmp_path):
    path = write(tmp_path, "population_size: 20\nspeciation:\n  target_species: 3\n")
    cfg = load_config(path, overrides={"seed": 5, "speciation": {"max_stagnation": 4}})
    assert (cfg.population_size, cfg.seed) == (20, 5)
    assert (cfg.speciation.target_species, cfg.speciation.max_stagnation) == (3, 4)
    assert cfg.speciation.threshold == SabreConfig().speciation.threshold
    assert cfg.source == str(path)


@pytest.mark.parametrize(("text", "key", "line", "fragment"), [
    ("seed: 1\nspeciation:\n  target_specie: 4\n", "speciation.target_specie", 3,
     "did you mean 'target_species'"),
    ("populaton_size: 10\n", "populaton_size", 1, "did you mean 'population_size'"),
    ("seed: 1\npopulation_size: 1\n", "population_size", 2, "must be >= 2"),
    ("operators:\n  add_edge: 1.5\n", "operators.add_edge", 2, "must be <= 1.0"),
    ("operators:\n  add_edge: often\n", "operators.add_edge", 2, "expected a number"),
    ("structure:\n  node_types: [SIN, TANHH]\n", "structure.node_types", 2, "'TANH'"),
    ("perturbation:\n  boundary: clamp\n", "perturbation.boundary", 2, "did you mean 'clip'"),
    ("selection: 3\n", "selection", 1, "expected a mapping"),
    ("fixed_structure: 1\n", "fixed_structure", 1, "expected true or false"),
    ("structure:\n  weight_bounds: [2, 1]\n", "structure.weight_bounds", 2, "exceeds upper"),
    ("max_generations: 2.5\n", "max_generations", 1, "expected an integer"),
])
def test_wrong_keys_and_values_name_file_line_and_key(tmp_path, text, key, line, fragment):
    path = write(tmp_path, text)
    with pytest.raises(SabreConfigError) as info:
        load_config(path)
    err = info.value
    assert (err.key, err.line, err.file) == (key, line, str(path))
    assert str(err).startswith(f"{path}:{line}: key {key!r}")
    assert fragment in str(err)
    assert isinstance(err, ValueError)


def test_invalid_yaml_and_missing_file_and_cross_checks(tmp_path):
    with pytest.raises(SabreConfigError, match=r"sabre.yml:3: YAML syntax error"):
        load_config(write(tmp_path, "seed: 1\nspeciation: [1\n"))
    with pytest.raises(SabreConfigError, match="nope.yml: file not found"):
        load_config(tmp_path / "nope.yml")
    with pytest.raises(SabreConfigError, match="no stop criterion"):
        config_from_dict({"max_evaluations": None})
    with pytest.raises(SabreConfigError, match="sigma_min"):
        config_from_dict({"perturbation": {"sigma_min": 0.6}})


def test_initial_graph_is_resolved_next_to_the_config_then_in_graphs(tmp_path):
    (tmp_path / "mine.yml").write_text("nodes: []\n")
    assert resolve_graph_path("mine.yml", str(tmp_path / "sabre.yml")) == tmp_path / "mine.yml"
    assert resolve_graph_path("easy4_cpg.yml", str(tmp_path / "sabre.yml")).name == \
        "easy4_cpg.yml"
    with pytest.raises(SabreConfigError, match="initial_graph.*not found"):
        resolve_graph_path("nowhere.yml", str(tmp_path / "sabre.yml"))
