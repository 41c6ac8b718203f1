"""Ctrl-C and SIGTERM: real signals to real ``bolero evolve`` processes, and the handler itself.

A terminal's Ctrl-C goes to every process of its foreground group (workers
included); SIGTERM from ``kill`` or a batch system goes to the main process.
Either stops the run after the current generation's checkpoint, with exit
130 or 143, and metadata.json saying "interrupted". A run started with Ctrl-C
ignored (``nohup``, a background job) keeps ignoring it.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from evolve_helpers import TINY_CONFIG

from bolero_app.evolution import StopFlag, sigint_stops
from bolero_app.evolution.signals import Aborted

#: Generations of a fraction of a second: 4 individuals, 0.4 s episodes, a budget that
#: never ends the run by itself.
FAST_CONFIG = (TINY_CONFIG.replace("population_size: 6", "population_size: 4")
               .replace("MaxTime: 2000", "MaxTime: 400")
               .replace("EvaluationCountdown: 500", "EvaluationCountdown: 100")
               .replace("MaxEvaluations: 100\n", "MaxEvaluations: 100000\n"))

# Start the command with SIGINT as given (default or ignored) whatever this test process
# got: under nohup or as a background job pytest itself starts with SIGINT ignored.
_LAUNCH = ("import os, signal, sys; signal.signal(signal.SIGINT, getattr(signal, sys.argv[1])); "
           "os.execv(sys.executable, [sys.executable, '-m', 'bolero_app.cli', *sys.argv[2:]])")


class EvolveProcess:
    """``bolero evolve`` in its own session (process group), as a terminal would run it."""

    def __init__(self, tmp_path: Path, *args: str, sigint: str = "SIG_DFL") -> None:
        config = tmp_path / "fast.yml"
        config.write_text(FAST_CONFIG, encoding="utf-8")
        self.out = tmp_path / "run"
        command = [sys.executable, "-c", _LAUNCH, sigint, "evolve", "--config", str(config),
                   "--out", str(self.out), *args]
        self.process = subprocess.Popen(command, start_new_session=True, text=True,
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE)

    def generations_logged(self) -> int:
        log = self.out / "logbook.csv"
        return max(0, len(log.read_text().splitlines()) - 1) if log.is_file() else 0

    def wait_for_generation(self, n: int = 1, timeout: float = 120.0) -> None:
        end = time.monotonic() + timeout
        while self.generations_logged() < n:
            if self.process.poll() is not None:
                raise AssertionError(f"bolero evolve ended early: {self.process.communicate()}")
            if time.monotonic() > end:
                self.kill()
                raise AssertionError(f"no generation {n} within {timeout} s")
            time.sleep(0.02)

    def signal(self, signum: int, group: bool = False) -> None:
        (os.killpg if group else os.kill)(self.process.pid, signum)

    def finish(self, timeout: float = 120.0) -> tuple[int, str, str]:
        try:
            out, err = self.process.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.kill()
            raise AssertionError("bolero evolve hung after the signal") from None
        return self.process.returncode, out, err

    def kill(self) -> None:
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.process.communicate()

    def metadata(self) -> dict:
        return json.loads((self.out / "metadata.json").read_text())

    def checkpoints(self) -> list[str]:
        return sorted(p.name for p in (self.out / "checkpoints").glob("gen_*.zip"))


def _clean(err: str) -> None:
    """No tracebacks, no Dask log lines, no broken pipes on stderr."""
    for noise in ("Traceback", "BrokenPipeError", "KeyboardInterrupt", "distributed.", "ERROR"):
        assert noise not in err, err


def _stopped_after_a_checkpoint(run: EvolveProcess, code: int, expected: int, reason: str) -> None:
    assert code == expected
    meta = run.metadata()
    assert meta["status"] == "interrupted" and meta["stop_reason"] == reason
    done = run.generations_logged()
    # Every logged generation has its checkpoint (gen_N holds N generations).
    assert run.checkpoints()[-1] == f"gen_{done:04d}.zip"
    summary = json.loads((run.out / "summary.json").read_text())
    assert summary["status"] == "interrupted" and summary["generations"] == done


# --- the handler, in this process -----------------------------------------------------------


@pytest.fixture
def handlers():
    """SIGINT and SIGTERM handlers put back after the test."""
    saved = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    yield
    for s, h in saved.items():
        signal.signal(s, h)


def test_sigterm_sets_the_flag_and_a_second_one_aborts(handlers):
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    flag = StopFlag()
    with sigint_stops(flag):
        os.kill(os.getpid(), signal.SIGTERM)
        assert flag and flag.reason == "terminated (SIGTERM)" and flag.exit_status == 143
        with pytest.raises(Aborted) as info:
            os.kill(os.getpid(), signal.SIGTERM)
    assert info.value.signum == signal.SIGTERM and isinstance(info.value, KeyboardInterrupt)
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL


def test_an_ignored_ctrl_c_stays_ignored_and_every_handler_comes_back(handlers):
    def mine(signum, frame):  # a handler of the embedding program
        raise AssertionError("not to be called")

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, mine)
    flag = StopFlag()
    with sigint_stops(flag):
        assert signal.getsignal(signal.SIGINT) == signal.SIG_IGN
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)
        assert not flag
        assert signal.getsignal(signal.SIGTERM) is not mine
    assert signal.getsignal(signal.SIGINT) == signal.SIG_IGN
    assert signal.getsignal(signal.SIGTERM) is mine


# --- real processes, real signals -----------------------------------------------------------


def test_sigterm_stops_a_pool_run_after_the_checkpoint(tmp_path):
    run = EvolveProcess(tmp_path, "--workers", "2")
    run.wait_for_generation(1)
    run.signal(signal.SIGTERM)  # the main process only, as kill(1) does
    code, out, err = run.finish()
    _stopped_after_a_checkpoint(run, code, 143, "terminated (SIGTERM)")
    assert out.strip() == str(run.out)
    assert "terminated (SIGTERM): stopping after this generation's checkpoint" in err
    _clean(err)


def test_ctrl_c_to_the_group_stops_a_dask_run_after_the_checkpoint(tmp_path):
    run = EvolveProcess(tmp_path, "--dask", "local:2")
    run.wait_for_generation(1)
    run.signal(signal.SIGINT, group=True)  # the terminal: main process and Dask workers
    code, out, err = run.finish()
    _stopped_after_a_checkpoint(run, code, 130, "interrupted (Ctrl-C)")
    assert f"continue with: bolero evolve --resume {run.out}" in err
    _clean(err)
    assert "warning:" not in err  # e.g. Dask's "Port 8787 is already in use"


@pytest.mark.slow
def test_ctrl_c_to_the_group_stops_a_pool_run_after_the_checkpoint(tmp_path):
    run = EvolveProcess(tmp_path, "--workers", "2")
    run.wait_for_generation(1)
    run.signal(signal.SIGINT, group=True)
    code, _, err = run.finish()
    _stopped_after_a_checkpoint(run, code, 130, "interrupted (Ctrl-C)")
    _clean(err)


def test_a_run_started_with_ctrl_c_ignored_keeps_running(tmp_path):
    run = EvolveProcess(tmp_path, "--workers", "1", "--max-generations", "3",
                        sigint="SIG_IGN")  # as under nohup
    run.wait_for_generation(1)
    run.signal(signal.SIGINT, group=True)
    code, _, err = run.finish()
    assert code == 0, err
    assert run.metadata()["status"] == "finished" and run.generations_logged() == 3


@pytest.mark.slow
def test_a_second_sigterm_aborts_and_the_last_checkpoint_resumes(tmp_path, cli):
    run = EvolveProcess(tmp_path, "--workers", "2")
    run.wait_for_generation(1)
    run.signal(signal.SIGTERM)
    time.sleep(0.05)
    run.signal(signal.SIGTERM)
    code, _, err = run.finish()
    assert code == 143
    meta = run.metadata()
    assert meta["status"] in ("aborted", "interrupted"), meta  # the first may end the run first
    if meta["status"] == "aborted":
        assert meta["stop_reason"].startswith("aborted (a second SIGTERM) during a generation")
    _clean(err)
    code, _, err = cli("evolve", "--resume", run.out, "--workers", "1",
                           "--max-generations", str(run.generations_logged() + 1), "--quiet")
    assert code == 0, err


# --- a worker killed in the middle of a run -------------------------------------------------


def _children(pid: int) -> list[int]:
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                if int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1]) == pid:
                    out.append(int(entry.name))
            except (OSError, ValueError):
                pass
    return out


def _cmdline(pid: int) -> str:
    try:
        return (Path("/proc") / str(pid) / "cmdline").read_bytes().decode(errors="replace")
    except OSError:
        return ""


def _workers(main: int) -> list[int]:
    """Evaluation workers: the forkserver's children (pool) or the spawned children (Dask)."""
    kids = _children(main)
    servers = [k for k in kids if "forkserver" in _cmdline(k)]
    if servers:
        return [w for s in servers for w in _children(s)]
    return [k for k in kids if "spawn_main" in _cmdline(k)]


def _cpu_ticks(pid: int) -> int:
    fields = (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()
    return int(fields[11]) + int(fields[12])


def _kill_a_busy_worker(run: EvolveProcess) -> None:
    """SIGKILL a worker while it evaluates (it used CPU in the last 0.1 s)."""
    end = time.monotonic() + 60
    while time.monotonic() < end:
        for pid in _workers(run.process.pid):
            try:
                before = _cpu_ticks(pid)
                time.sleep(0.1)
                if _cpu_ticks(pid) - before >= 3:
                    os.kill(pid, signal.SIGKILL)
                    return
            except (OSError, ValueError):
                continue
    raise AssertionError("no busy worker to kill")


@pytest.mark.slow
@pytest.mark.parametrize("backend", [["--workers", "2"], ["--dask", "local:2"]],
                         ids=["pool", "dask"])
def test_a_killed_worker_is_one_line_and_costs_no_results(tmp_path, backend):
    run = EvolveProcess(tmp_path, *backend, "--max-generations", "6")
    run.wait_for_generation(1)
    _kill_a_busy_worker(run)
    code, _, err = run.finish()
    assert code == 0, err
    _clean(err)
    lost = [line for line in err.splitlines() if line.startswith("warning:")]
    assert len(lost) == 1 and "no results are lost" in lost[0], err
    assert run.metadata()["status"] == "finished" and run.generations_logged() == 6
    failed = [line for line in (run.out / "fitness_log.csv").read_text().splitlines()[1:]
              if line.split(",")[3] == "True"]
    assert not failed  # every evaluation ran to the end
