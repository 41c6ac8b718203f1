"""A configuration never runs code: only registered components and interface classes are built."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import textwrap

import pytest

from bolero_core import registry
from bolero_core.config import from_dict
from bolero_core.environment.objective_functions import ObjectiveFunction
from bolero_core.errors import ConfigError, RegistryError


def test_os_system_in_a_config_does_not_run(tmp_path):
    marker = tmp_path / "FILE"
    config = tmp_path / "learning.yml"
    config.write_text(f'Environment:\n  type: os.system\n  command: "id > {marker}"\n')
    proc = subprocess.run([sys.executable, "-m", "bolero_app.cli", "run", str(config),
                           "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, cwd=tmp_path, timeout=120,
                          env={**os.environ, "COLUMNS": "300"})
    assert not marker.exists()
    assert proc.returncode == 2
    lines = (proc.stdout + proc.stderr).strip().splitlines()
    assert len(lines) == 1, lines
    assert "learning.yml:2: Environment: 'os.system' is not a registered component" in lines[0]
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("type_name, message", [
    ("os.system", "is not a registered component type, and a config may import only from"),
    ("os:system", "may import only from the packages bolero, bolero_core"),
    ("builtins.eval", "may import only from"),
    ("subprocess.Popen", "may import only from"),
    ("bolero_app.cli.__main__.App", "of public names"),  # importing __main__ would run the CLI
    ("bolero_core.registry._import_dotted", "of public names"),
    ("bolero_core.registry.lookup", "'bolero_core.registry.lookup' is a function, not a component"),
    ("bolero_core.registry:importlib.import_module", "names a module, not a component class"),
    ("bolero_core.controller.Controller",
     r"'bolero_core.controller.Controller' \(Controller\) is not a component class: not a "
     "subclass of Environment$"),
    ("bolero_core.optimizer.CMAESOptimizer", r"\(CMAESOptimizer\) is an Optimizer, not an Environment"),
    ("cmaes_optimizer", r"'cmaes_optimizer' \(CMAESOptimizer\) is an Optimizer, not an Environment"),
    ("bolero_core.no_such_module.Thing", "cannot import module 'bolero_core.no_such_module'"),
])
def test_what_a_type_may_not_name(tmp_path, cli_error, type_name, message):
    config = tmp_path / "learning.yml"
    config.write_text(f"Environment:\n  type: {type_name!r}\n")
    line = cli_error("run", config, "--out", tmp_path / "out")
    assert line.startswith(f"error: {config}:2: Environment: ")
    assert re.search(message, line), line


def test_nested_components_are_checked_too():
    with pytest.raises(ConfigError, match=r"^BehaviorSearch\.optimizer: 'subprocess\.Popen' is "
                                          "not a registered component type"):
        from_dict({"BehaviorSearch": {"type": "just_optimizer",
                                      "optimizer": {"type": "subprocess.Popen", "args": "id"}}})
    with pytest.raises(ConfigError, match="is a function, not a component class"):
        from_dict({"BehaviorSearch": {"type": "just_optimizer",
                                      "optimizer": {"type": "bolero_core.config.from_dict"}}})


def test_section_interfaces_are_checked_before_construction():
    with pytest.raises(ConfigError, match=r"BehaviorSearch: 'objective_function' "
                                          r"\(ObjectiveFunction\) is an Environment, not a "
                                          "BehaviorSearch or ContextualBehaviorSearch"):
        from_dict({"BehaviorSearch": {"type": "objective_function"}})
    objects = from_dict({"Optimizer": {"type": "bolero_core.optimizer.cmaes:CMAESOptimizer"},
                         "Behavior": {"type": "bolero_core.representation.linear.LinearBehavior"}})
    assert type(objects["Optimizer"]).__name__ == "CMAESOptimizer"
    assert type(objects["Behavior"]).__name__ == "LinearBehavior"


@pytest.fixture
def side_effect_package(tmp_path, monkeypatch):
    """A package outside the allowed ones whose import writes a marker file."""
    package = tmp_path / "pkgs" / "untrusted_components"
    package.mkdir(parents=True)
    marker = tmp_path / "imported"
    (package / "__init__.py").write_text(textwrap.dedent(f"""\
        from pathlib import Path
        from bolero_core.environment.objective_functions import ObjectiveFunction

        Path({str(marker)!r}).write_text("imported")


        class Sphere(ObjectiveFunction):
            pass
        """))
    monkeypatch.syspath_prepend(str(package.parent))
    monkeypatch.setenv("PYTHONPATH", str(package.parent) + os.pathsep
                       + os.environ.get("PYTHONPATH", ""))
    monkeypatch.setattr(registry, "_ALLOWED", set())
    monkeypatch.delitem(sys.modules, "untrusted_components", raising=False)
    yield marker
    sys.modules.pop("untrusted_components", None)


def test_a_package_that_is_not_allowed_is_never_imported(side_effect_package):
    with pytest.raises(RegistryError, match="may import only from"):
        registry.lookup("untrusted_components.Sphere")
    assert not side_effect_package.exists()


def test_an_allowed_package_builds_its_interface_classes(side_effect_package, tmp_path, cli):
    config = tmp_path / "learning.yml"
    config.write_text("Environment:\n  type: untrusted_components.Sphere\n  n_params: 2\n"
                      "BehaviorSearch:\n  type: just_optimizer\n  optimizer:\n"
                      "    type: cmaes_optimizer\n    random_state: 0\n"
                      "Controller:\n  n_episodes: 2\n")
    code, _, err = cli("run", config, "--out", tmp_path / "out", "--quiet",
                       "--allow-import", "untrusted_components")
    assert code == 0, err
    assert side_effect_package.exists()
    assert (tmp_path / "out" / "feedbacks.csv").exists()
    # even an allowed package offers only its interface classes
    with pytest.raises(RegistryError, match="is not a component class: not a subclass of Environment, BehaviorSearch"):
        registry.lookup("untrusted_components.Path")
    assert issubclass(registry.lookup("untrusted_components.Sphere"), ObjectiveFunction)


@pytest.mark.parametrize("name", ["a.b", "_private", "", "not valid", "class"])
def test_allow_package_takes_top_level_names_only(name):
    with pytest.raises(RegistryError, match="top-level package names"):
        registry.allow_package(name)


def test_allowed_packages_are_first_party_and_component_providers():
    allowed = registry.allowed_packages()
    assert {"bolero", "bolero_core", "sabre", "locomotion_env"} <= set(allowed)
    assert "os" not in allowed and "bolero_app" not in allowed
