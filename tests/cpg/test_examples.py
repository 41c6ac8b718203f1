"""The CPG examples run (short versions)."""

from __future__ import annotations

import importlib.util
import sys

import pytest
from cpg_helpers import ROOT

pytest.importorskip("mujoco")


def _load(name: str):
    path = ROOT / "examples" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"example_{name}", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def test_run_graph_in_mujoco_walks_forward(capsys):
    result = _load("run_graph_in_mujoco").main(["--seconds", "4"])
    assert result["torso_contact_s"] is None
    assert result["forward_m"] > 0.4
    assert abs(result["lateral_m"]) < 0.3
    assert "mean_speed_m_s" in capsys.readouterr().out


def test_cpg_build_and_edit(tmp_path, capsys):
    out = _load("cpg_build_and_edit").main(str(tmp_path / "out"))
    assert (out / "cpg_example.yml").is_file() and (out / "cpg_example.png").is_file()
    assert "max difference" in capsys.readouterr().out
