"""Configuration files: building the right objects, each kind of error, ``bolero run``."""

from __future__ import annotations

import csv
import textwrap

import numpy as np
import pytest
import yaml

from bolero_core import registry
from bolero_core.config import build_controller, from_dict, from_yaml, load
from bolero_core.controller import ContextualController, Controller
from bolero_core.environment.objective_functions import ObjectiveFunction
from bolero_core.errors import ConfigError
from bolero_core.optimizer import CMAESOptimizer

LEARNING = """\
Environment:
  type: objective_function
  name: Rosenbrock
  n_params: 2
  random_state: 0
BehaviorSearch:
  type: bolero_core.behavior_search.black_box_search.JustOptimizer
  optimizer:
    type: cmaes_optimizer
    variance: 0.5
    random_state: 0
Controller:
  MaxEvaluations: 60
  n_episodes_before_test: 30
"""


def write(tmp_path, text, name="learning.yml"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def test_config_builds_the_right_objects(tmp_path):
    objects = from_yaml(write(tmp_path, LEARNING))
    env, search = objects["Environment"], objects["BehaviorSearch"]
    assert isinstance(env, ObjectiveFunction) and env.name == "Rosenbrock"
    assert isinstance(search.optimizer, CMAESOptimizer)  # nested component built first
    assert search.optimizer.variance == 0.5
    assert objects["Controller"] == {"MaxEvaluations": 60, "n_episodes_before_test": 30}


def test_build_controller_runs(tmp_path):
    controller = build_controller(write(tmp_path, LEARNING))
    assert type(controller) is Controller and controller.n_episodes == 60
    assert controller.learn().shape == (60,)
    assert len(controller.test_results_) == 2


def test_contextual_config_gives_contextual_controller():
    config = {
        "Environment": {"type": "contextual_objective_function", "random_state": 0},
        "BehaviorSearch": {
            "type": "bolero_core.behavior_search.black_box_search.JustContextualOptimizer",
            "optimizer": {"type": "creps_optimizer", "random_state": 0}},
        "Controller": {"n_episodes": 30, "record_contexts": True},
    }
    controller = build_controller(config)
    assert isinstance(controller, ContextualController)
    controller.learn()
    assert len(controller.contexts_) == 30


def test_camel_case_keys_pass_through_unchanged():
    seen = {}

    def factory(**keys):
        seen.update(keys)
        return ObjectiveFunction()

    registry.register("test_camel_env", factory)
    try:
        from_dict({"Environment": {"type": "test_camel_env", "MaxTime": 40000,
                                   "FeetNodeNames": [{"name": "Sphere.012"}]}})
    finally:
        registry.unregister("test_camel_env")
    assert seen == {"MaxTime": 40000, "FeetNodeNames": [{"name": "Sphere.012"}]}


def test_config_dir_is_given_to_components_that_ask(tmp_path):
    seen = {}

    class WithConfigFile(ObjectiveFunction):
        def __init__(self, ConfigFile=None, config_dir=None):  # noqa: N803 - Listing 2's key
            super().__init__()
            seen.update(ConfigFile=ConfigFile, config_dir=config_dir)

    registry.register("test_config_file_env", WithConfigFile)
    try:
        from_yaml(write(tmp_path, """\
            Environment:
              type: test_config_file_env
              ConfigFile: GaussConfig/Sabre.yml
            """))
    finally:
        registry.unregister("test_config_file_env")
    assert seen == {"ConfigFile": "GaussConfig/Sabre.yml", "config_dir": str(tmp_path)}


@pytest.mark.parametrize("text, message", [
    ("Controller:\n  n_episode: 3\n",
     r"learning\.yml:2: Controller: unknown key 'n_episode' \(did you mean 'n_episodes'"),
    ("Environment:\n  type: objective_functoin\n",
     r"learning\.yml:2: Environment: unknown component type 'objective_functoin' "
     r"\(did you mean 'objective_function'"),
    ("Environment:\n  type: objective_function\n  n_param: 2\n",
     r"learning\.yml:3: Environment: unknown key 'n_param' for 'objective_function' "
     r"\(did you mean 'n_params'"),
    ("BehaviorSearch:\n  type: bolero_core.behavior_search.black_box_search.JustOptimizer\n"
     "  optimizer:\n    type: cmaes_optimizer\n    varianc: 2.0\n",
     r"learning\.yml:5: BehaviorSearch\.optimizer: unknown key 'varianc' for 'cmaes_optimizer' "
     r"\(did you mean 'variance'"),
    ("Enviroment:\n  type: objective_function\n",
     r"learning\.yml:1: unknown section 'Enviroment' \(did you mean 'Environment'"),
    ("Environment:\n  type: no_such_module_xyz.Thing\n",
     r"learning\.yml:2: Environment: 'no_such_module_xyz.Thing' is not a registered component "
     "type, and a config may import only from the packages bolero, bolero_core"),
    ("Environment:\n  type: bolero_core.no_such_module_xyz.Thing\n",
     r"learning\.yml:2: Environment: cannot import module 'bolero_core.no_such_module_xyz'"),
    ("Environment:\n  type: set_context\n",
     r"learning\.yml:2: Environment: 'set_context' needs 'contextual_environment', 'context'"),
    ("Environment:\n  type: objective_function\n  n_params: [1, 2\n",
     r"learning\.yml:4: YAML syntax error"),
    ("Environment:\n  type: 3\n", r"learning\.yml:2: Environment: 'type' must be a component"),
    ("- just a list\n", r"learning\.yml:1: a configuration must be a mapping"),
    ("Controller:\n  MaxEvaluations: 3\n  n_episodes: 4\n",
     r"learning\.yml:3: Controller: 'n_episodes' sets 'n_episodes' a second time"),
])
def test_error_messages_name_file_line_section_and_key(tmp_path, text, message):
    with pytest.raises(ConfigError, match=message):
        from_yaml(write(tmp_path, text))


def test_constructor_errors_are_config_errors(tmp_path):
    path = write(tmp_path, "Environment:\n  type: objective_function\n  name: Rosenbrock\n"
                           "BehaviorSearch:\n  type: cmaes_optimizer\n")
    with pytest.raises(ConfigError, match=r"learning.yml:5: BehaviorSearch: 'cmaes_optimizer' "
                                          r"\(CMAESOptimizer\) is an Optimizer, not a BehaviorSearch"):
        build_controller(path)
    bad = write(tmp_path, "Environment:\n  type: objective_function\n  n_params: 0\n", "bad.yml")
    with pytest.raises(ConfigError, match=r"bad.yml:2: Environment: cannot initialise ObjectiveFunction: .*must be > 0"):
        build_controller(bad)
    missing = write(tmp_path, "Controller:\n  n_episodes: 3\n", "no_env.yml")
    with pytest.raises(ConfigError, match="no_env.yml: section 'Environment' is missing"):
        build_controller(missing)
    with pytest.raises(ConfigError, match="nope.yml: file not found"):
        load(tmp_path / "nope.yml")


def test_from_dict_without_file_names_the_section():
    with pytest.raises(ConfigError, match=r"^Environment: unknown key 'foo'"):
        from_dict({"Environment": {"type": "objective_function", "foo": 1}})


def test_bolero_run_writes_results(tmp_path, cli, monkeypatch):
    config = write(tmp_path, LEARNING)
    out = tmp_path / "out"
    result = cli("run", config, "--out", out, "--quiet")
    assert result.code == 0, result.err
    with open(out / "feedbacks.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["episode", "feedback"] and len(rows) == 61
    best = np.load(out / "best_parameters.npy")
    assert best.shape == (2,)
    resolved = yaml.safe_load((out / "config.yml").read_text())
    assert resolved["Controller"]["n_episodes"] == 60
    assert (out / "JustOptimizer.pickle").exists()  # BOLeRo's name: the search's class
    # default folder: runs/<stem>-<timestamp> under the current folder
    monkeypatch.chdir(tmp_path)
    result = cli("run", config)
    runs = list((tmp_path / "runs").iterdir())
    assert result.code == 0 and len(runs) == 1 and runs[0].name.startswith("learning-")
    assert "60 episodes" in result.err


def test_bolero_run_reports_config_errors_in_one_line(tmp_path, cli):
    config = write(tmp_path, "Environment:\n  type: objective_function\nController:\n"
                             "  n_episode: 3\n")
    code, _, err = cli("run", config, "--out", tmp_path / "o")
    assert code == 2
    assert "learning.yml:4: Controller: unknown key 'n_episode'" in err
    assert "Traceback" not in err
    assert not (tmp_path / "o").exists()


@pytest.mark.slow
def test_paper_listing_2_shape_runs(tmp_path, cli):
    """SABRE on the locomotion environment, configured like the paper's Listing 2."""
    from bolero_data import graphs_dir

    (tmp_path / "Sabre.yml").write_text(
        f"population_size: 4\nmax_evaluations: 8\ninitial_graph: {graphs_dir() / 'easy4_cpg.yml'}\n")
    config = write(tmp_path, """\
        BehaviorSearch:
          type: sabre_behaivor_search
          ConfigFile: Sabre.yml
        Environment:
          type: locomotion_environment
          EvaluationCountdown: 1000
          MaxTime: 2000
        Controller:
          GenerateFitnessLog: true
          LogResults: true
          MaxEvaluations: 8
        """)
    out = tmp_path / "out"
    result = cli("run", config, "--out", out, "--quiet")
    assert result.code == 0, result.err
    assert (out / "feedbacks.csv").read_text().count("\n") == 9
