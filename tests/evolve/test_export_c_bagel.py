"""graph export --c-bagel refuses what c_bagel would not run alike and flags MEDIAN."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import bagel
from bolero_app.evolution.export import ExportError, export_c_bagel, to_c_bagel

NODES = ("nodes:\n- {id: 1, type: INPUT, name: x}\n"
         "- {id: 2, type: PIPE, name: p, inputs: [{name: in1, type: MEDIAN, bias: 0, default: 0}]}\n"
         "- {id: 3, type: OUTPUT, name: y}\nedges:\n")


def test_more_than_256_edges_at_a_port_is_refused():
    text = NODES + "- {fromNodeId: 1, toNodeId: 2, weight: 1}\n" * 257
    with pytest.raises(ExportError, match=r"c_bagel cannot run this graph: .*257 edges at "
                                          r"input port 'in1'; c_bagel keeps at most 256"):
        to_c_bagel(bagel.Graph.from_yaml_string(text.replace("MEDIAN", "SUM")))


def test_median_is_exported_with_a_warning_and_the_file_is_clean(tmp_path):
    text = NODES + "- {fromNodeId: 1, toNodeId: 2, weight: 1}\n- {fromNodeId: 2, toNodeId: 3, weight: 1}\n"
    g = bagel.Graph.from_yaml_string(text)
    with pytest.warns(bagel.BagelWarning, match="c_bagel differs here: .*MEDIAN"):
        out = export_c_bagel(g, tmp_path / "flat.yml")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", bagel.BagelWarning)
        problems = bagel.portability.c_bagel_problems(out)
    assert [p.fatal for p in problems] == [False]  # only the MEDIAN note: nothing c_bagel misreads
    xs = np.array([[1.0], [np.nan], [-2.0]])
    np.testing.assert_array_equal(bagel.load_graph(out).compile().run(xs), g.compile().run(xs))
