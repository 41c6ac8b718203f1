"""Shared pieces of the evolve tests: a tiny configuration and one tiny run per session."""

from __future__ import annotations

import atexit
import shutil
import tempfile
from pathlib import Path

from bolero_app.cli import main

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples" / "locomotion"

#: A run that takes seconds: 6 individuals, 2 s episodes.
TINY_CONFIG = """\
BehaviorSearch:
  type: sabre_behavior_search
  population_size: 6
  perturbation: {sigma_init: 0.02, indpb: 0.3}
Environment:
  type: locomotion_environment
  MaxTime: 2000
  EvaluationCountdown: 500
Controller:
  MaxEvaluations: 100
Evolve:
  TimeLimit: null
  KeepCheckpoints: 2
"""

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def is_png(path: Path) -> bool:
    """True for a file that starts with the PNG signature and is not tiny."""
    data = Path(path).read_bytes()
    return data[:8] == PNG_MAGIC and len(data) > 2000


def is_mp4(path: Path) -> bool:
    """True for an ISO media file (``ftyp`` box first) that is not tiny."""
    data = Path(path).read_bytes()
    return data[4:8] == b"ftyp" and len(data) > 2000


def write_tiny_config(folder: Path) -> Path:
    """Write the tiny configuration into ``folder`` and return its path."""
    path = Path(folder) / "tiny.yml"
    path.write_text(TINY_CONFIG, encoding="utf-8")
    return path


_SESSION: dict[str, Path] = {}


def tiny_run() -> Path:
    """A finished 2-generation run (made once per test session through the CLI)."""
    if "run" not in _SESSION:
        folder = Path(tempfile.mkdtemp(prefix="bolero-evolve-test-"))
        atexit.register(shutil.rmtree, folder, ignore_errors=True)
        config = write_tiny_config(folder)
        out = folder / "run"
        try:
            main(["evolve", "--config", str(config), "--max-generations", "2", "--workers", "1",
                  "--out", str(out), "--quiet"])
        except SystemExit as exc:
            if exc.code not in (0, None):
                raise RuntimeError(f"bolero evolve failed with status {exc.code}") from None
        _SESSION["run"] = out
    return _SESSION["run"]
