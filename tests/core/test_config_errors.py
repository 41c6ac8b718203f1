"""Every bad configuration is exit 2 and one line naming the right file, line and key.

The cases of issue 14 ("errors that blame the wrong file or none", "silently accepted",
resource limits), through ``bolero run`` and ``bolero evolve --config`` as a user meets them.
The files are read by the one loader (bagel.yamltext) whatever command reads them.
"""

from __future__ import annotations

import re
import textwrap
from pathlib import Path

import pytest

from bolero_core.limits import MAX_EPISODE_STEPS, MAX_POPULATION_SIZE
from locomotion_env import EnvConfigError, load_env_config
from sabre import SabreConfigError, load_config

OBJECTIVE = """\
Environment:
  type: objective_function
  name: Sphere
  n_params: 2
BehaviorSearch:
  type: just_optimizer
  optimizer:
    type: cmaes_optimizer
    random_state: 0
Controller:
  MaxEvaluations: 4
"""


def write(folder: Path, text: str, name: str = "learning.yml") -> Path:
    path = folder / name
    path.write_text(textwrap.dedent(text))
    return path


@pytest.fixture
def run_error(cli_error, tmp_path):
    """``run_error(text)``: write ``learning.yml``, run ``bolero run`` on it; (path, line)."""
    def run(text: str) -> tuple[Path, str]:
        config = write(tmp_path, text)
        return config, cli_error("run", config, "--out", tmp_path / "out", "--quiet")

    return run


@pytest.fixture
def evolve_error(cli_error, tmp_path):
    """``evolve_error(text)``: write ``evolve.yml``, run ``bolero evolve --config`` on it."""
    def run(text: str) -> tuple[Path, str]:
        config = write(tmp_path, text, "evolve.yml")
        return config, cli_error("evolve", "--config", config, "--out", tmp_path / "run",
                                 "--quiet")

    return run


# --- silently accepted before: now errors -------------------------------------------------

def test_a_duplicate_key_is_an_error(run_error, evolve_error):
    config, line = evolve_error("""\
        Environment:
          type: locomotion_environment
          MaxTime: 10000
          MaxTime: 2000
        """)
    assert line == f"error: {config}:4: duplicate key 'MaxTime' (first at line 3)"
    config, line = run_error(OBJECTIVE + "  MaxEvaluations: 9\n")
    assert line.startswith(f"error: {config}:12: duplicate key 'MaxEvaluations'")


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n"])
def test_an_empty_config_file_is_an_error(run_error, evolve_error, tmp_path, text):
    config, line = evolve_error(text)
    assert line.startswith(f"error: {config}:1: the configuration is empty")
    assert not (tmp_path / "run").exists()
    config, line = run_error(text)
    assert line.startswith(f"error: {config}:1: the configuration is empty")


def test_empty_sabre_and_environment_files_are_errors(tmp_path):
    empty = write(tmp_path, "# nothing here\n", "sabre.yml")
    with pytest.raises(SabreConfigError, match=re.escape(f"{empty}:1: the SABRE configuration "
                                                         "is empty; write {} to take every")):
        load_config(empty)
    with pytest.raises(EnvConfigError, match=re.escape(f"{empty}:1: the environment "
                                                       "configuration is empty")):
        load_env_config(empty)
    explicit = write(tmp_path, "{}\n", "defaults.yml")
    assert load_config(explicit).population_size == 100
    assert load_env_config(explicit).max_time_ms == 30000


@pytest.mark.parametrize("key, value, problem", [
    ("MaxEvaluations", "0", "expected a positive integer, got 0"),
    ("MaxEvaluations", "-1", "expected a positive integer, got -1"),
    ("MaxEvaluations", "2.5", "expected a positive integer, got 2.5"),
    ("MaxEvaluations", "many", "expected a positive integer, got 'many'"),
    ("Seed", "-1", "expected a non-negative integer, got -1"),
    ("Seed", "1.5", "expected a non-negative integer, got 1.5"),
    ("Seed", "true", "expected a non-negative integer, got True"),
    ("n_episodes_before_test", "0", "expected a positive integer, got 0"),
    ("LogResults", "3", "expected true or false, got 3"),
    ("evaluator", "os.system", "expected an evaluator factory"),
])
def test_bad_controller_values_are_errors(run_error, evolve_error, key, value, problem):
    text = OBJECTIVE.replace("  MaxEvaluations: 4\n", f"  {key}: {value}\n")
    config, line = run_error(text)
    assert line.startswith(f"error: {config}:11: Controller: {key}: {problem}"), line
    if key in ("MaxEvaluations", "Seed"):  # bolero evolve reads the same section
        text = f"Controller:\n  {key}: {value}\n"
        config, line = evolve_error(text)
        assert line.startswith(f"error: {config}:2: Controller: {key}: {problem}"), line


def test_good_controller_values_still_run(cli, tmp_path):
    config = write(tmp_path, OBJECTIVE.replace("  MaxEvaluations: 4\n",
                                               "  MaxEvaluations: 3\n  Seed: 7\n  Verbose: 0\n"))
    code, _, err = cli("run", config, "--out", tmp_path / "out", "--quiet")
    assert code == 0, err
    assert (tmp_path / "out" / "feedbacks.csv").read_text().count("\n") == 4


# --- errors that blamed the wrong file, or none ----------------------------------------------

SABRE_KEY_CASES = [
    ("population_size: 1", "population_size", "must be >= 2, got 1"),
    ("population_size: lots", "population_size", "expected an integer, got 'lots'"),
    ("populaton_size: 16", "populaton_size", "did you mean 'population_size'"),
    ("seed: -3", "seed", "must be >= 0, got -3"),
    ("max_evaluations: 0", "max_evaluations", "must be >= 1, got 0"),
    ("initial_population: random", "initial_population", "is not one of"),
    ("recombination: discret", "recombination", "did you mean 'discrete'"),
    ("fixed_structure: 1", "fixed_structure", "expected true or false"),
    ("hall_of_fame_size: 0", "hall_of_fame_size", "must be >= 1"),
    ("perturbation: {sigma_init: -1}", "perturbation.sigma_init", "must be > 0.0"),
    ("perturbation: {boundary: clamp}", "perturbation.boundary", "did you mean 'clip'"),
    ("perturbation: {sigma_min: 0.9}", "perturbation.sigma_min", "exceeds sigma_max"),
    ("speciation: {target_specie: 3}", "speciation.target_specie", "did you mean"),
    ("selection: 3", "selection", "expected a mapping"),
    ("structure: {node_types: [SIN, TANHH]}", "structure.node_types", "'TANH'"),
    ("structure: {weight_bounds: [2, 1]}", "structure.weight_bounds", "exceeds upper"),
    ("operators: {add_edge: 1.5}", "operators.add_edge", "must be <= 1.0"),
]


@pytest.mark.parametrize("entry, key, problem", SABRE_KEY_CASES)
def test_a_bad_sabre_key_names_the_users_file_and_line(run_error, evolve_error, entry, key,
                                                       problem):
    """The keys replace those of sabre/default_sabre.yml: the error is the user's, not its."""
    text = f"BehaviorSearch:\n  type: sabre_behavior_search\n  {entry}\n"
    config, line = evolve_error(text)
    assert "default_sabre" not in line
    assert line.startswith(f"error: {config}:3: BehaviorSearch: key {key!r}: "), line
    assert problem in line
    # bolero run builds the same search through the registry
    run_text = text + "Environment:\n  type: locomotion_environment\n  MaxTime: 1000\n"
    config, line = run_error(run_text)
    assert "default_sabre" not in line
    assert line.startswith(f"error: {config}:3: BehaviorSearch: key {key!r}: "), line


def test_an_error_in_the_sabre_config_file_names_that_file(evolve_error, tmp_path):
    sabre = write(tmp_path, "seed: 1\npopulation_size: 1\n", "my_sabre.yml")
    config, line = evolve_error("""\
        BehaviorSearch:
          type: sabre_behavior_search
          ConfigFile: my_sabre.yml
        """)
    assert line == (f"error: {sabre}:2: key 'population_size': must be >= 2, got 1"), line


def test_a_stop_criterion_removed_in_the_section_is_the_sections_error(evolve_error):
    config, line = evolve_error("""\
        BehaviorSearch:
          type: sabre_behavior_search
          max_evaluations: null
        """)
    assert line.startswith(f"error: {config}:3: BehaviorSearch: key 'max_evaluations': the run "
                           "has no stop criterion"), line


def test_a_missing_initial_graph_names_the_users_line(evolve_error):
    config, line = evolve_error("""\
        BehaviorSearch:
          type: sabre_behavior_search
          population_size: 4
          initial_graph: no_such_graph.yml
        """)
    assert line.startswith(f"error: {config}:4: BehaviorSearch: key 'initial_graph': graph file "
                           "'no_such_graph.yml' not found"), line


@pytest.mark.parametrize("where", ["Controller", "BehaviorSearch", "Environment"])
def test_a_yaml_tag_is_an_error_with_file_and_line(run_error, evolve_error, where):
    sections = {
        "Controller": "Controller:\n  MaxEvaluations: !!python/object/apply:os.system [id]\n",
        "BehaviorSearch": "BehaviorSearch:\n  type: sabre_behavior_search\n"
                          "  initial_graph: !!python/name:os.system ''\n",
        "Environment": "Environment:\n  type: locomotion_environment\n  MaxTime: !secret 3\n",
    }
    text = sections[where]
    line_no = text.count("\n")
    config, line = evolve_error(text)
    assert line.startswith(f"error: {config}:{line_no}: YAML tag "), line
    assert "not allowed" in line
    config, line = run_error(text)
    assert line.startswith(f"error: {config}:{line_no}: YAML tag "), line


def test_a_yaml_tag_in_a_sabre_file_names_it(evolve_error, tmp_path):
    sabre = write(tmp_path, "seed: 1\nstructure:\n  node_types: !!set {SIN: null}\n",
                  "tagged.yml")
    _, line = evolve_error("BehaviorSearch:\n  type: sabre_behavior_search\n"
                                             "  ConfigFile: tagged.yml\n")
    assert line.startswith(f"error: {sabre}:3: YAML tag "), line


@pytest.mark.parametrize("entry, key, problem", [
    ("MaxTime: -5", "MaxTime", "must be positive, got -5"),
    ("MaxTime: .nan", "MaxTime", "expected a number, got nan"),
    ("EvaluationCountdown: 40000", "EvaluationCountdown", "must be in [0, MaxTime)"),
    ("FeetNodeNames: fl_foot", "FeetNodeNames", "expected a list of foot geom names"),
    ("StartPoseNoise: -1", "StartPoseNoise", "must be >= 0"),
    ("MaxTimee: 3", "MaxTimee", "unknown environment key 'MaxTimee' (did you mean 'MaxTime'"),
])
def test_a_bad_environment_key_names_file_line_and_key(run_error, evolve_error, entry, key,
                                                       problem):
    text = f"Environment:\n  type: locomotion_environment\n  {entry}\n"
    config, line = evolve_error(text)
    assert line.startswith(f"error: {config}:3: "), line
    assert key in line and problem in line
    config, line = run_error(text)
    assert line.startswith(f"error: {config}:3: Environment: "), line
    assert key in line and problem in line


def test_environment_file_errors_name_file_line_and_key(tmp_path):
    path = write(tmp_path, "Environment:\n  MaxTime: 3000\n  ControlPeriod: 5\n", "env.yml")
    with pytest.raises(EnvConfigError, match=re.escape(f"{path}:3: ControlPeriod: must be a "
                                                       "whole multiple")):
        load_env_config(path)
    path = write(tmp_path, "MaxTime: 3000\nMaxTime: 4000\n", "env.yml")
    with pytest.raises(EnvConfigError, match=re.escape(f"{path}:2: duplicate key 'MaxTime'")):
        load_env_config(path)


# --- resource limits ---------------------------------------------------------------------

def test_a_huge_population_is_refused_before_anything_is_allocated(evolve_error, tmp_path):
    config, line = evolve_error("""\
        BehaviorSearch:
          type: sabre_behavior_search
          population_size: 100000000000
        """)
    assert line == (f"error: {config}:3: BehaviorSearch: key 'population_size': must be <= "
                    f"{MAX_POPULATION_SIZE} (the limit bolero_core.limits.MAX_POPULATION_SIZE), "
                    "got 100000000000")
    sabre = write(tmp_path, f"population_size: {MAX_POPULATION_SIZE + 1}\n", "big.yml")
    with pytest.raises(SabreConfigError, match=re.escape(f"{sabre}:1: key 'population_size': "
                                                         "must be <=")):
        load_config(sabre)
    assert load_config(write(tmp_path, f"population_size: {MAX_POPULATION_SIZE}\n",
                             "edge.yml")).population_size == MAX_POPULATION_SIZE


@pytest.mark.parametrize("entry, key", [
    ("hall_of_fame_size: 100000000", "hall_of_fame_size"),
    ("speciation: {target_species: 100000000}", "speciation.target_species"),
    ("selection: {min_species_size: 100000000}", "selection.min_species_size"),
    ("structure: {max_added_nodes: 100000000}", "structure.max_added_nodes"),
    ("structure: {max_kernels: 100000000}", "structure.max_kernels"),
])
def test_other_sizes_have_limits_too(tmp_path, entry, key):
    path = write(tmp_path, entry + "\n", "sabre.yml")
    with pytest.raises(SabreConfigError, match=re.escape(f"{path}:1: key {key!r}: must be <= ")):
        load_config(path)


def test_an_alias_bomb_in_feet_node_names_stops_early(run_error, evolve_error):
    levels = ["  a0: &a0 [fl_foot, fl_foot, fl_foot, fl_foot, fl_foot, fl_foot, fl_foot, "
              "fl_foot, fl_foot]"]
    for i in range(1, 9):
        levels.append(f"  a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    text = ("Anchors:\n" + "\n".join(levels) + "\n"
            "Environment:\n  type: locomotion_environment\n  FeetNodeNames: *a8\n")
    config, line = evolve_error(text)
    assert re.match(rf"error: {re.escape(str(config))}:\d+: the document expands to more than "
                    r"1000000 YAML values", line), line
    config, line = run_error(text)
    assert "expands to more than 1000000 YAML values" in line


def test_an_episode_over_the_step_limit_is_refused(run_error, evolve_error):
    config, line = evolve_error("""\
        Environment:
          type: locomotion_environment
          MaxTime: 1000000000
        """)
    assert line.startswith(f"error: {config}:3: MaxTime: an episode of 1e+09 ms at "
                           "PhysicsTimestep 2 ms is 5e+08 physics steps, more than the limit "
                           f"of {MAX_EPISODE_STEPS}"), line
    config, line = run_error("""\
        Environment:
          type: locomotion_environment
          MaxTime: 30000
          ControlPeriod: 0.001
          PhysicsTimestep: 0.001
        """)
    assert line.startswith(f"error: {config}:5: Environment: PhysicsTimestep: an episode of "), line


def test_a_long_value_is_shortened_in_the_message(run_error):
    text = OBJECTIVE + "  LogResults: " + "x" * 5000 + "\n"
    config, line = run_error(text)
    assert line.startswith(f"error: {config}:12: Controller: LogResults: expected true or false")
    assert len(line) < len(str(config)) + 200


@pytest.mark.parametrize("entry, key", [
    ("BehaviorSearch:\n  type: sabre_behavior_search\n  ConfigFile: ~nosuchuser_x/s.yml\n",
     "ConfigFile"),
    ("BehaviorSearch:\n  type: sabre_behavior_search\n  initial_graph: ~nosuchuser_x/g.yml\n",
     "initial_graph"),
])
def test_an_unknown_home_folder_is_a_config_error(run_error, evolve_error, entry, key):
    config, line = evolve_error(entry)
    assert line.startswith(f"error: {config}:3: BehaviorSearch: "), line
    assert key in line and "no home folder for user 'nosuchuser_x'" in line
    run_text = entry + "Environment:\n  type: locomotion_environment\n  MaxTime: 1000\n"
    if key == "ConfigFile":  # bolero run reads the initial graph only when learning starts
        config, line = run_error(run_text)
        assert line.startswith(f"error: {config}:3: BehaviorSearch: key 'ConfigFile': "), line


@pytest.mark.parametrize("command", [("run",), ("evolve", "--config")])
def test_a_config_path_under_an_unknown_home_folder(cli_error, tmp_path, command):
    line = cli_error(*command, "~nosuchuser_x/learning.yml", "--out", tmp_path / "o")
    assert line == ("error: ~nosuchuser_x/learning.yml: cannot expand '~nosuchuser_x': no home "
                    "folder for user 'nosuchuser_x'")


def test_bolero_run_without_a_behavior_search_is_one_line(run_error):
    text = OBJECTIVE.split("BehaviorSearch:")[0] + "Controller:\n  MaxEvaluations: 4\n"
    config, line = run_error(text)
    assert line == f"error: {config}: section 'BehaviorSearch' is missing (bolero run learns with it)"
