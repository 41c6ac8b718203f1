"""The shipped robot models, kept as MuJoCo Menagerie keeps them: one folder per robot with
its files, classes and keyframe; every scene steps without a MuJoCo warning; the former flat
file names still resolve."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest
from loco_helpers import ROBOTS, TEST_DATA

import bolero_data
import locomotion_env as le
from locomotion_env.config import resolve_scene_path

ROBOT_FOLDERS = sorted(p for p in ROBOTS.iterdir() if p.is_dir())
SCENES = sorted(ROBOTS.rglob("*.xml")) + [TEST_DATA / "quad8.xml"]


def _step(model: mujoco.MjModel, steps: int = 500) -> mujoco.MjData:
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, "home")
    if key >= 0:
        mujoco.mj_resetDataKeyframe(model, data, key)  # home pose and home controls
    mujoco.mj_step(model, data, steps)
    return data


def _warnings(data: mujoco.MjData) -> dict[str, int]:
    return {mujoco.mjtWarning(i).name: int(w.number) for i, w in enumerate(data.warning)
            if w.number}


def test_the_shipped_robots_are_found():
    assert [p.name for p in ROBOT_FOLDERS] == ["easy4"]
    assert bolero_data.robots_dir().resolve() == ROBOTS.resolve()
    assert bolero_data.shipped_robot_files() == ["easy4/easy4.xml", "easy4/ground.xml",
                                                 "easy4/scene.xml"]
    assert "quad8.xml" not in str(bolero_data.shipped_robot_files())  # a test robot only


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.relative_to(p.parents[1]).as_posix())
def test_every_scene_steps_without_warnings(path: Path):
    model = mujoco.MjModel.from_xml_path(str(path))
    data = _step(model)
    assert _warnings(data) == {}, path
    assert np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all()


@pytest.mark.parametrize("folder", ROBOT_FOLDERS, ids=lambda p: p.name)
def test_the_environment_model_of_every_robot_steps_without_warnings(folder: Path):
    name = folder.name
    robot = le.load_robot(le.EnvConfig.from_mapping({"RobotScene": f"{name}/{name}.xml",
                                                     "GroundScene": f"{name}/ground.xml"}))
    data = _step(robot.model)
    assert _warnings(data) == {}
    assert data.ncon > 0  # standing on the ground


@pytest.mark.parametrize("folder", ROBOT_FOLDERS, ids=lambda p: p.name)
def test_every_robot_folder_is_kept_as_menagerie_keeps_it(folder: Path):
    robot_file = folder / f"{folder.name}.xml"
    for f in (robot_file, folder / "scene.xml", folder / "ground.xml", folder / "README.md",
              folder / "CHANGELOG.md"):
        assert f.is_file(), f
    assert "Requires MuJoCo" in (folder / "README.md").read_text()
    spec = mujoco.MjSpec.from_file(str(robot_file))
    assert spec.find_default("visual") is not None and spec.find_default("collision") is not None
    assert spec.key("home") is not None
    model = spec.compile()
    visual = model.geom_group == 2
    assert visual.any()
    assert (model.geom_contype[visual] == 0).all() and (model.geom_conaffinity[visual] == 0).all()
    collision = model.geom_group == 3
    assert collision.any() and (model.geom_contype[collision] > 0).all()
    scene = mujoco.MjModel.from_xml_path(str(folder / "scene.xml"))
    assert scene.nu == model.nu and scene.nbody == model.nbody  # the robot plus a static ground


@pytest.mark.parametrize("old", sorted(bolero_data.LEGACY_ROBOT_FILES))
def test_the_former_flat_names_still_resolve(old: str):
    new = bolero_data.LEGACY_ROBOT_FILES[old]
    config = le.EnvConfig()
    assert resolve_scene_path(old, config, "RobotScene") == (ROBOTS / new).resolve()
    assert bolero_data.shipped_robot_name(ROBOTS / new) == new


def test_former_names_give_the_same_model_and_episode():
    old = le.load_robot(le.EnvConfig.from_mapping({"RobotScene": "easy4.xml",
                                                   "GroundScene": "ground.xml", "MaxTime": 2000}))
    new = le.load_robot(le.EnvConfig.from_mapping({"MaxTime": 2000}))
    assert old.robot_path == new.robot_path and old.ground_path == new.ground_path
    assert le.EnvConfig().robot_scene == "easy4/easy4.xml"
    assert le.EnvConfig().ground_scene == "easy4/ground.xml"
    a = le.simulate_episode(le.sine_trot(), old).metrics(old)
    b = le.simulate_episode(le.sine_trot(), new).metrics(new)
    assert a.as_dict() == b.as_dict()


def test_a_shipped_name_never_leaves_the_robots_folder():
    assert bolero_data.shipped_robot_file("../pyproject.toml") is None
    assert bolero_data.shipped_robot_file("/etc/passwd") is None
    assert bolero_data.shipped_robot_file("easy4/easy4.xml") == ROBOTS / "easy4" / "easy4.xml"
    assert bolero_data.shipped_robot_name("/etc/passwd") is None
