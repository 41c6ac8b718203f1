"""``examples/evolve_python_api.py`` runs and writes what it says."""

from __future__ import annotations

import runpy
import sys

from evolve_helpers import ROOT, is_png


def test_python_api_example(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(sys, "argv", ["evolve_python_api.py", "--keep", str(tmp_path)])
    runpy.run_path(str(ROOT / "examples" / "evolve_python_api.py"), run_name="__main__")
    out = capsys.readouterr().out
    assert "max_generations 2 reached" in out and "ms per step" in out
    assert is_png(tmp_path / "learning_curve.png") and is_png(tmp_path / "gait.png")
    assert (tmp_path / "controller_c_bagel.yml").is_file()
    assert (tmp_path / "run" / "summary.json").is_file()
