"""``bolero graph new cpg`` and ``bolero plot cpg``."""

from __future__ import annotations

from cpg_helpers import DEFAULT_GRAPH

import bagel
from bagel.cpg import spec_from_graph
from bagel.cpg.plot import resolve_leg_joint


def test_graph_new_cpg_writes_a_controller(tmp_path, cli):
    out = tmp_path / "my.yml"
    result = cli("graph", "new", "cpg", "--legs", "3", "--joints-per-leg", "2", "--kernels", "4",
                 "--frequency", "1.2", "-o", out)
    assert result.code == 0, result.err
    assert result.err.startswith(f"wrote {out}: 3 legs x 2 joints x 4 kernels, 6 outputs, ")
    g = bagel.load_graph(out)
    spec = spec_from_graph(g)
    assert (len(spec.legs), len(spec.joints), spec.frequency) == (3, 6, 1.2)
    assert all(len(j.kernels) == 4 for j in spec.joints)
    result = cli("graph", "new", "cpg", "-o", out)
    assert result.code == 2 and "exists already" in result.err
    result = cli("graph", "new", "cpg", "--frequency", "9", "-o", out, "--force")
    assert result.code == 2 and "outside its bounds" in result.err
    assert "Traceback" not in result.err


def test_plot_cpg_writes_the_figure(tmp_path, cli):
    out = tmp_path / "fig.png"
    result = cli("plot", "cpg", DEFAULT_GRAPH, "-o", out, "--leg", "1", "--joint", "knee")
    assert result.code == 0, result.err
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000


def test_plot_cpg_default_joint_and_bad_leg(tmp_path, cli):
    g = tmp_path / "small.yml"
    assert cli("graph", "new", "cpg", "--legs", "2", "--joints-per-leg", "2", "--kernels", "1",
               "-o", g).code == 0
    assert resolve_leg_joint(bagel.load_graph(DEFAULT_GRAPH)) == ("fl", "fl_hip_pitch")
    result = cli("plot", "cpg", g, "-o", tmp_path / "f.pdf")
    assert result.code == 0 and (tmp_path / "f.pdf").stat().st_size > 1000
    result = cli("plot", "cpg", g, "-o", tmp_path / "f.png", "--leg", "leg3")
    assert result.code == 2 and "no leg 'leg3'" in result.err
