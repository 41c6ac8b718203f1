"""The shipped modules in graphs/lib are the graphs bagel.cpg.modules builds."""

from __future__ import annotations

import pytest

import bagel
from bagel.cpg import modules
from bagel.nodetypes import ATOMIC_TYPES


@pytest.mark.parametrize("name", sorted(modules.library()))
def test_shipped_module_is_up_to_date(lib_dir, name):
    assert (lib_dir / name).read_text() == modules.module_text(name), (
        "regenerate with: python -c \"from bagel.cpg.modules import write_library; "
        "write_library('graphs/lib')\"")


@pytest.mark.parametrize("name", sorted(modules.library()))
def test_modules_use_atomic_nodes_only(lib_dir, name):
    g = bagel.load_graph(lib_dir / name)
    assert {n.type for n in g.nodes} <= set(ATOMIC_TYPES)
    assert g.output_names, "a module has outputs"


def test_only_the_phase_accumulator_holds_state(lib_dir):
    for name in modules.library():
        g = bagel.load_graph(lib_dir / name)
        loops = [e for e in g.edges if e.is_self_loop]
        delays = bagel.delay_edges(g)
        if name == modules.PHASE_FILE:
            assert len(loops) == 1 and g.node(loops[0].to_id).type == "MOD"
        else:
            assert not loops and not delays, f"{name} must be stateless"
