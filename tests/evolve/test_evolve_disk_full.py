"""A full disk during a run: one error naming the file (exit 2), no temporary files left,
metadata.json "failed", the last checkpoint intact, and a resume that ends with the same numbers.

The disk is real when this process may mount one (a 1 MB tmpfs, filled to 150 KB free):
the kernel's ENOSPC, raised where Python writes or closes. Without that right (not root)
the same test runs on a simulated disk: every file written into the run folder is cut
off after 100 KB with ENOSPC (a patched ``io.open``, through which pathlib, ``open`` and
``os.fdopen`` all go), so the large best-graph files fail and the small ones fit, as on
the real disk.
"""

from __future__ import annotations

import errno
import io
import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest
from evolve_helpers import tiny_run, write_tiny_config

from bolero_app.evolution.disk_full import _target

FREE_BYTES = 150 * 1024  # room for config, metadata and gen_0000.zip, not for generation 0
FILE_LIMIT = 100 * 1024  # simulated: larger files do not fit


class _Capped:
    """A file object whose writes fail with ENOSPC after ``limit`` bytes."""

    def __init__(self, f, limit: int) -> None:
        self._f, self._left = f, limit

    def write(self, data):
        if len(data) > self._left:
            self._f.write(data[: self._left])
            self._left = 0
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        self._left -= len(data)
        return self._f.write(data)

    def __getattr__(self, name):
        return getattr(self._f, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self._f.close()

    def __iter__(self):
        return iter(self._f)


class SmallDisk:
    """A folder whose writes run out of space (see the module docstring)."""

    def __init__(self, base: Path, monkeypatch) -> None:
        self.root = base / "disk"
        self.root.mkdir()
        self._monkeypatch = monkeypatch
        mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m", "tmpfs", str(self.root)],
                                 capture_output=True)
        self.real = mounted.returncode == 0
        if self.real:
            stats = os.statvfs(self.root)
            filler = self.root / "filler"
            filler.write_bytes(b"\0" * (stats.f_bavail * stats.f_frsize - FREE_BYTES))
        else:
            real_open = io.open
            root = str(self.root)

            def capped_open(file, mode="r", *args, **kwargs):
                f = real_open(file, mode, *args, **kwargs)
                name = os.readlink(f"/proc/self/fd/{file}") if isinstance(file, int) else str(file)
                writing = any(c in mode for c in "wax+")
                return _Capped(f, FILE_LIMIT) if writing and name.startswith(root) else f

            monkeypatch.setattr(io, "open", capped_open)

    def free(self) -> None:
        """Make room again."""
        if self.real:
            (self.root / "filler").unlink()
        else:
            self._monkeypatch.undo()

    def close(self) -> None:
        if self.real:
            subprocess.run(["umount", "-l", str(self.root)], capture_output=True)


@pytest.fixture
def small_disk(tmp_path, monkeypatch):
    disk = SmallDisk(tmp_path, monkeypatch)
    yield disk
    disk.close()


def test_a_full_disk_names_the_file_keeps_the_checkpoint_and_resumes_exactly(cli, tmp_path,
                                                                            small_disk):
    config = write_tiny_config(tmp_path)
    out = small_disk.root / "run"
    code, _, err = cli("evolve", "--config", config, "--max-generations", "2",
                       "--workers", "1", "--out", out, "--quiet")
    assert code == 2, err
    line = err.strip().splitlines()[-1]
    assert line.startswith("error: ") and "No space left on device" in line, err
    named = Path(line[len("error: "):].split(": cannot write:")[0])
    assert named.parent in (out, out / "best", out / "checkpoints"), line  # the file itself
    assert "the last checkpoint gen_0000.zip is intact" in line
    assert f"bolero evolve --resume {out}" in line
    assert "Traceback" not in err and "internal error" not in err
    assert not [p for p in out.rglob("*") if p.name.endswith(".tmp")]
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["status"] == "failed" and "No space left on device" in meta["stop_reason"]

    small_disk.free()
    code, _, err = cli("evolve", "--resume", out, "--workers", "1", "--quiet")
    assert code == 0, err
    full = tiny_run()  # the same configuration, never interrupted
    for name in ("fitness_log.csv", "species.csv", "best.yml"):
        assert (out / name).read_bytes() == (full / name).read_bytes(), name
    shutil.rmtree(out)  # the tmpfs is unmounted lazily; leave it empty


def test_temporary_names_map_to_the_files_being_written(tmp_path):
    assert _target(tmp_path / ".summary.json.tmp") == tmp_path / "summary.json"
    assert _target(tmp_path / ".gen_0003.zip.k2j4_x.tmp") == tmp_path / "gen_0003.zip"
    assert _target(tmp_path / "gen_0001_flat.yml.tmp") == tmp_path / "gen_0001_flat.yml"
