"""``bolero graph new cpg`` and ``bolero plot cpg``."""

from __future__ import annotations

import pytest
from cpg_helpers import DEFAULT_GRAPH

import bagel
from bagel.cpg import spec_from_graph
from bolero_app.cli import main


def _main(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main(args)
    return exc.value.code, capsys.readouterr()


def test_graph_new_cpg_writes_a_controller(tmp_path, capsys):
    out = tmp_path / "my.yml"
    code, _ = _main(["graph", "new", "cpg", "--legs", "3", "--joints-per-leg", "2",
                     "--kernels", "4", "--frequency", "1.2", "-o", str(out)], capsys)
    assert code in (0, None)
    g = bagel.load_graph(out)
    spec = spec_from_graph(g)
    assert (len(spec.legs), len(spec.joints), spec.frequency) == (3, 6, 1.2)
    assert all(len(j.kernels) == 4 for j in spec.joints)
    code, io = _main(["graph", "new", "cpg", "-o", str(out)], capsys)
    assert code == 2 and "exists already" in io.err
    code, io = _main(["graph", "new", "cpg", "--frequency", "9", "-o", str(out), "--force"],
                     capsys)
    assert code == 2 and "outside its bounds" in io.err and "Traceback" not in io.err


def test_plot_cpg_writes_the_figure(tmp_path, capsys):
    out = tmp_path / "fig.png"
    code, _ = _main(["plot", "cpg", str(DEFAULT_GRAPH), "-o", str(out), "--leg", "1",
                     "--joint", "knee"], capsys)
    assert code in (0, None)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000


def test_plot_cpg_default_joint_and_bad_leg(tmp_path, capsys):
    g = tmp_path / "small.yml"
    _main(["graph", "new", "cpg", "--legs", "2", "--joints-per-leg", "2", "--kernels", "1",
           "-o", str(g)], capsys)
    from bagel.cpg.plot import resolve_leg_joint

    assert resolve_leg_joint(bagel.load_graph(DEFAULT_GRAPH)) == ("fl", "fl_hip_pitch")
    code, _ = _main(["plot", "cpg", str(g), "-o", str(tmp_path / "f.pdf")], capsys)
    assert code in (0, None) and (tmp_path / "f.pdf").stat().st_size > 1000
    code, io = _main(["plot", "cpg", str(g), "-o", str(tmp_path / "f.png"), "--leg", "leg3"],
                     capsys)
    assert code == 2 and "no leg 'leg3'" in io.err
