"""Every results folder's ``metadata.json`` records the version of every package a run uses.

The expected names are read from pyproject.toml here (not from the code under test): every
runtime requirement, every extra's requirement that is installed, and what those require in
turn (mujoco's own ``mujoco-core`` decides the physics as much as ``mujoco`` does).
"""

from __future__ import annotations

import json
import re
import tomllib
from importlib import metadata as importlib_metadata

from evolve_helpers import ROOT, tiny_run

from bolero_app.evolution import RunLayout
from bolero_app.evolution.metadata import package_versions

LEARNING = """\
Environment: {type: objective_function, name: Sphere, n_params: 2, random_state: 0}
BehaviorSearch:
  type: just_optimizer
  optimizer: {type: cmaes_optimizer, variance: 0.5, random_state: 0}
Controller: {MaxEvaluations: 10}
"""


def _name(requirement: str) -> str:
    """The PEP 503 name of a requirement string (``imageio[ffmpeg]>=2`` -> ``imageio``)."""
    return re.sub(r"[-_.]+", "-", re.match(r"[A-Za-z0-9._-]+", requirement).group(0)).lower()


def _version(name: str) -> str | None:
    try:
        return importlib_metadata.version(name)
    except importlib_metadata.PackageNotFoundError:
        return None


def _expected() -> dict[str, str]:
    """Installed version of every package pyproject.toml names, and of some they require."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    names = {_name(r) for r in project["dependencies"]}
    names |= {_name(r) for extra in project["optional-dependencies"].values() for r in extra}
    # brought in by a requirement or its extra: dask[distributed], imageio[ffmpeg], mujoco
    names |= {"pybolero", "distributed", "imageio-ffmpeg", "mujoco-core"}
    return {n: v for n in sorted(names) if (v := _version(n)) is not None}


def _check(packages: dict[str, str | None], where: str) -> None:
    expected = _expected()
    assert {"pybolero", "mujoco", "mujoco-core", "numpy", "deap", "cma", "scipy",
            "gymnasium", "movement-primitives", "scikit-optimize"} <= set(expected)
    missing = sorted(n for n in expected if n not in packages)
    wrong = sorted(f"{n} {packages[n]} (installed {v})" for n, v in expected.items()
                   if n in packages and packages[n] != v)
    assert not missing and not wrong, f"{where}: missing {missing}, wrong {wrong}"
    # pybolero's extras that are not installed here are recorded as such, not left out
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    for extra in project["optional-dependencies"].values():
        for name in map(_name, extra):
            assert name in packages, f"{where}: {name} not recorded"


def test_package_versions_record_every_package_pyproject_names_and_their_requirements():
    versions = package_versions()
    _check(versions, "package_versions()")
    assert list(versions) == sorted(versions)
    assert all(v is None or isinstance(v, str) for v in versions.values())


def test_evolve_results_folder_records_every_package():
    meta = json.loads(RunLayout(tiny_run()).metadata.read_text(encoding="utf-8"))
    _check(meta["packages"], "bolero evolve metadata.json")


def test_run_results_folder_records_every_package(tmp_path, cli):
    config = tmp_path / "learning.yml"
    config.write_text(LEARNING, encoding="utf-8")
    out = tmp_path / "out"
    result = cli("run", config, "--out", out, "--quiet")
    assert result.code == 0, result.err
    meta = json.loads((out / "metadata.json").read_text(encoding="utf-8"))
    _check(meta["packages"], "bolero run metadata.json")
    assert meta["status"] == "finished" and meta["seed"] == 0
    assert meta["start_time"] <= meta["end_time"]
    for key in ("python", "platform", "hostname", "cpu_count", "command", "git_commit"):
        assert key in meta, key


def test_a_named_start_records_what_it_requires_and_marks_what_is_missing():
    versions = package_versions(("mujoco", "no-such-distribution"))
    assert versions["mujoco"] == _version("mujoco")
    assert versions["mujoco-core"] == _version("mujoco-core")  # mujoco's own requirement
    assert versions["no-such-distribution"] is None
    assert "deap" not in versions  # mujoco does not require it
