"""The documentation's commands run: every block of README.md and docs/cli.md marked runnable.

A block is runnable when the line before its fence is ``<!-- runnable -->`` (docs/architecture.md,
"Runnable documentation"). The blocks of one file run in order, in one temporary folder that
holds a link to the repository's ``examples/``, as real subprocesses:

- a ``bash`` block runs with ``bash -e -o pipefail`` and must exit with 0;
- a ``console`` block is a transcript: each ``$ `` line runs on its own and must exit with 0,
  and its stdout must be the lines below it (a line ``...`` stands for any lines).

The test budgets (:data:`TEST_BUDGETS`) make the blocks fast and keep them off the network:
``pip install -e .`` installs the checkout without resolving its dependencies (a throw-away
virtual environment on top of the installed ones), ``bolero evolve`` stops after 20
evaluations, ``pytest`` collects the suite instead of running it (this suite is that run).
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import venv
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MARKER = "<!-- runnable -->"
DOCUMENTS = ("README.md", "docs/cli.md")

#: (pattern, replacement) applied to every runnable command before it runs.
TEST_BUDGETS: tuple[tuple[str, str], ...] = (
    (r'pip install -e "\.\[(\w+)\]"', rf'pip install --no-deps -e "{ROOT}[\1]"'),
    (r"pip install -e \.(?=\s|$)", f"pip install --no-deps -e {ROOT}"),
    (r"\bbolero evolve\b(?![^\n&|;]*(?:--max-evaluations|-n)\b)",
     "bolero evolve --max-evaluations 20"),
    (r"(?<![\w./-])pytest\s*$", f"pytest --collect-only -q -p no:cacheprovider {ROOT}"),
    (r"runs/evolve-<timestamp>", "runs/evolve-*"),
)


@dataclass(frozen=True)
class Block:
    """One fenced block of a document."""

    where: str  # file:line of the fence
    language: str
    text: str


def runnable_blocks(path: Path) -> list[Block]:
    """The blocks of ``path`` that follow the marker line.

    Raises
    ------
    AssertionError
        For a marker that is not followed by a ``bash`` or ``console`` block.
    """
    lines = path.read_text(encoding="utf-8").splitlines()
    blocks = []
    for i, line in enumerate(lines):
        if line.strip() != MARKER:
            continue
        fence = lines[i + 1] if i + 1 < len(lines) else ""
        language = fence.removeprefix("```").strip()
        where = f"{path.relative_to(ROOT)}:{i + 2}"
        assert fence.startswith("```") and language in ("bash", "console"), (
            f"{where}: {MARKER} must be followed by a ```bash or ```console block")
        end = next(j for j in range(i + 2, len(lines)) if lines[j].startswith("```"))
        blocks.append(Block(where, language, "\n".join(lines[i + 2:end])))
    return blocks


def with_budgets(command: str) -> str:
    for pattern, replacement in TEST_BUDGETS:
        command = re.sub(pattern, replacement, command, flags=re.MULTILINE)
    return command


def transcript(text: str) -> list[tuple[str, list[str]]]:
    """``$ command`` lines of a console block, each with the output lines below it."""
    steps: list[tuple[str, list[str]]] = []
    for line in text.splitlines():
        if line.startswith("$ "):
            steps.append((line[2:], []))
        elif steps:
            steps[-1][1].append(line)
    return steps


def output_matches(expected: list[str], actual: list[str]) -> bool:
    """``expected`` equals ``actual``, a line ``...`` matching any lines (none included)."""
    if not expected:
        return not actual
    if expected[0] == "...":
        return any(output_matches(expected[1:], actual[k:]) for k in range(len(actual) + 1))
    return bool(actual) and actual[0] == expected[0] and output_matches(expected[1:], actual[1:])


def _run(command: str, folder: Path, env: dict[str, str], timeout: float):
    return subprocess.run(["bash", "-e", "-o", "pipefail", "-c", with_budgets(command)],
                          cwd=folder, env=env, capture_output=True, text=True, timeout=timeout)


def run_blocks(blocks: list[Block], folder: Path, env: dict[str, str],
               timeout: float = 600) -> None:
    """Run the blocks in order in ``folder``; fail naming the block, command and output."""
    (folder / "examples").symlink_to(ROOT / "examples")
    for block in blocks:
        steps = ([(block.text, None)] if block.language == "bash"
                 else transcript(block.text))
        for command, expected in steps:
            done = _run(command, folder, env, timeout)
            report = (f"{block.where}: {with_budgets(command)!r} exited with {done.returncode}"
                      f"\n--- stdout\n{done.stdout}\n--- stderr\n{done.stderr}")
            assert done.returncode == 0, report
            if expected is not None:
                assert output_matches(expected, done.stdout.splitlines()), (
                    f"{report}\n--- expected\n" + "\n".join(expected))


def _environment(path_first: Path | None = None) -> dict[str, str]:
    env = {**os.environ, "MUJOCO_GL": "egl", "COLUMNS": "100"}
    if path_first is not None:
        env["PATH"] = f"{path_first}{os.pathsep}{env['PATH']}"
        env.pop("PYTHONPATH", None)
    return env


# ------------------------------------------------------------------------------ the checks
def test_the_documents_have_runnable_blocks():
    found = {name: runnable_blocks(ROOT / name) for name in DOCUMENTS}
    assert len(found["README.md"]) >= 3 and len(found["docs/cli.md"]) >= 2
    readme = "\n".join(b.text for b in found["README.md"])
    assert "pip install -e ." in readme and "bolero evolve" in readme and "pytest" in readme


def test_test_budgets_and_transcripts():
    assert with_budgets("pip install -e . && bolero evolve") == (
        f"pip install --no-deps -e {ROOT} && bolero evolve --max-evaluations 20")
    assert with_budgets('pip install -e ".[test]" && pytest').endswith(
        f"pytest --collect-only -q -p no:cacheprovider {ROOT}")
    assert with_budgets("bolero evolve --seed 3") == "bolero evolve --max-evaluations 20 --seed 3"
    assert with_budgets("bolero evolve -n 5") == "bolero evolve -n 5"
    assert with_budgets("bolero evolve --max-evaluations 7") == "bolero evolve --max-evaluations 7"
    assert with_budgets("pytest -m slow") == "pytest -m slow"
    assert transcript("$ a\nx\n...\n$ b") == [("a", ["x", "..."]), ("b", [])]
    assert output_matches(["OK a", "...", "OK z"], ["OK a", "OK b", "OK c", "OK z"])
    assert output_matches(["OK a", "..."], ["OK a"])
    assert not output_matches(["OK a", "OK b"], ["OK a", "OK c"])
    assert not output_matches(["x"], ["x", "y"])


def test_docs_cli_runnable_blocks(tmp_path):
    run_blocks(runnable_blocks(ROOT / "docs" / "cli.md"), tmp_path, _environment(), timeout=120)


def test_bolero_evolve_with_20_evaluations(tmp_path):
    """The main job as a real subprocess, with a budget of 20 evaluations."""
    done = subprocess.run(["bolero", "evolve", "--max-evaluations", "20", "--out", "run"],
                          cwd=tmp_path, env=_environment(), capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "run"  # the results folder, as given
    assert re.match(r".*: best fitness \S+, forward speed \S+ m/s", done.stderr.splitlines()[-1])
    summary = json.loads((tmp_path / "run" / "summary.json").read_text(encoding="utf-8"))
    assert summary["evaluations"] >= 20 and (tmp_path / "run" / "best.yml").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]


@pytest.mark.slow
def test_readme_runnable_blocks(tmp_path):
    """README's quick start in a fresh virtual environment (on top of the installed packages):
    ``pip install -e .`` builds and installs the checkout and its ``bolero`` script."""
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(system_site_packages=True, with_pip=True).create(env_dir)
    work = tmp_path / "work"
    work.mkdir()
    run_blocks(runnable_blocks(ROOT / "README.md"), work, _environment(env_dir / "bin"))
    assert (env_dir / "bin" / "bolero").is_file()
    assert len(list((work / "runs").glob("evolve-*/report/index.html"))) == 1
