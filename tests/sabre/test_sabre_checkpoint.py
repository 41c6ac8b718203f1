"""SABRE checkpoints: JSON and BAGEL YAML in a ZIP archive, no pickle, exact, checked on reading."""

from __future__ import annotations

import json
import pickle
import zipfile
from pathlib import Path

import numpy as np
import pytest
from sabre_helpers import quick_settings, start_pattern, state_summary, two_kernel_task

import bagel
from bolero_core.evaluation import InProcessEvaluator
from sabre import CheckpointError, Sabre
from sabre.checkpoint import read_checkpoint, remove_temporaries, write_checkpoint


def _run(tmp_path: Path, generations: int = 3, **extra) -> tuple[Sabre, Path]:
    path = tmp_path / "run.ckpt"
    sabre = Sabre(quick_settings(max_generations=generations, checkpoint={"path": str(path)},
                                 **extra), start_pattern(1))
    sabre.run(InProcessEvaluator(two_kernel_task()))
    return sabre, path


def _rewrite(path: Path, change) -> None:
    """Apply ``change(state)`` to the checkpoint's JSON and write it back (still well-formed)."""
    state, graphs = read_checkpoint(path)
    change(state)
    for key in ("format", "version"):
        state.pop(key)
    write_checkpoint(path, state, graphs)


def test_a_checkpoint_is_json_and_bagel_yaml_and_loads_without_unpickling(tmp_path, monkeypatch):
    sabre, path = _run(tmp_path)
    with zipfile.ZipFile(path) as archive:
        names = archive.namelist()
        state = json.loads(archive.read("checkpoint.json"))
        texts = [archive.read(n).decode() for n in names if n.startswith("graphs/")]
    assert names[0] == "checkpoint.json" and all(n.endswith(".yml") for n in names[1:])
    assert state["format"] == "sabre-checkpoint" and state["version"] == 2
    assert state["rng"]["bit_generator"] == "PCG64"
    assert state["rng"]["state"] == sabre.rng.bit_generator.state
    for text in texts:  # every graph is a plain BAGEL file
        bagel.Graph.from_yaml_string(text)
    entry = state["genomes"][state["population"][0]]
    assert texts[entry["graph"]] == sabre.population[0].graph.to_yaml_string()
    assert entry["node_innovation"] == sabre.population[0].node_innovation

    def refuse(*args, **kwargs):
        raise AssertionError("a checkpoint must never be unpickled")

    for name in ("load", "loads", "Unpickler"):
        monkeypatch.setattr(pickle, name, refuse)
    restored = Sabre.from_checkpoint(path)
    assert state_summary(restored) == state_summary(sabre)


def test_the_restored_state_is_the_same_objects_and_graphs(tmp_path):
    sabre, path = _run(tmp_path, generations=4, selection={"elitism": 2})
    restored = Sabre.from_checkpoint(path)
    assert restored.config == sabre.config and restored.registry == sabre.registry
    assert [g.graph for g in restored.population] == [g.graph for g in sabre.population]
    assert [h.graph for h in restored.hall_of_fame] == [h.graph for h in sabre.hall_of_fame]
    assert restored.template.graph == sabre.template.graph
    for a, b in zip(restored.population, sabre.population, strict=True):
        assert (a.node_innovation, a.edge_innovation, a.added_nodes, a.added_edges, a.sigma,
                a.metrics, a.failed, a.born) == (b.node_innovation, b.edge_innovation,
                                                 b.added_nodes, b.added_edges, b.sigma,
                                                 b.metrics, b.failed, b.born)
    # a species member is the population's object, as before the checkpoint
    members = [m for sp in restored.species for m in sp.members]
    assert members and all(any(m is p for p in restored.population) for m in members)
    assert [dict(r) for r in restored.logbook] == [dict(r) for r in sabre.logbook]
    assert restored.logbook.header == sabre.logbook.header
    assert np.array_equal(restored.rng.random(5), sabre.rng.random(5))
    # the child graphs SABRE never edits are shared again, as copies share them in a run
    kernel = next(n.name for n in restored.template.graph.nodes if n.type == "SUBGRAPH")
    children = {id(n.subgraph) for g in restored.population for n in g.graph.nodes
                if n.name == kernel}
    assert len(children) == 1


def test_the_run_continues_exactly_after_a_checkpoint_in_the_middle_of_a_generation(tmp_path):
    task = two_kernel_task()
    reference = Sabre(quick_settings(), start_pattern(1))
    reference.run(InProcessEvaluator(task))
    sabre = Sabre(quick_settings(), start_pattern(1))
    for _ in range(2):
        graphs = [g.graph for g in sabre.ask()]
        sabre.tell(InProcessEvaluator(task).map(graphs, sabre.pending_seeds()))
    sabre.ask()  # generation 2 bred, not evaluated
    sabre.save_checkpoint(tmp_path / "mid.ckpt", extra={"note": "mid-generation"})
    restored = Sabre.from_checkpoint(tmp_path / "mid.ckpt")
    assert restored.checkpoint_extra == {"note": "mid-generation"}
    assert [g.uid for g in restored.ask()] == [g.uid for g in sabre.ask()]
    restored.run(InProcessEvaluator(task))
    assert state_summary(restored) == state_summary(reference)


@pytest.mark.parametrize("change, key", [
    (lambda s: s.pop("config"), "config"),
    (lambda s: s["config"].pop("values"), "config.values"),
    (lambda s: s["config"]["values"].update(population_size=-3), "config.values.population_size"),
    (lambda s: s["counters"].update(generation="4"), "counters.generation"),
    (lambda s: s["rng"].update(bit_generator="os.system"), "rng.bit_generator"),
    (lambda s: s["rng"].update(state={"state": 1}), "rng.state"),
    (lambda s: s["registry"]["keys"].append(["node", 3]), "registry.keys"),
    (lambda s: s["genomes"][0].update(fitness=["x"]), "genomes[0].fitness"),
    (lambda s: s["genomes"][1].pop("sigma"), "genomes[1].sigma"),
    (lambda s: s["genomes"][0].update(graph=10 ** 6), "genomes[0].graph"),
    (lambda s: s["population"].append(10 ** 6), "population[12]"),
    (lambda s: s["species"][0].update(members="all"), "species[0].members"),
    (lambda s: s["hall_of_fame"].pop("maxsize"), "hall_of_fame.maxsize"),
    (lambda s: s["logbook"]["records"].append(3), "logbook.records[3]"),
])
def test_wrong_content_names_the_file_and_the_key(tmp_path, change, key):
    _, path = _run(tmp_path)
    _rewrite(path, change)
    with pytest.raises(CheckpointError) as info:
        Sabre.from_checkpoint(path)
    message = str(info.value)
    assert message.startswith(f"{path}: key '{key}"), message  # key or an item of it
    assert info.value.key.startswith(key) and not info.value.damaged
    assert len(message.splitlines()) == 1


def test_a_graph_that_does_not_load_is_named(tmp_path):
    _, path = _run(tmp_path)
    state, graphs = read_checkpoint(path)
    graphs[state["genomes"][2]["graph"]] = "nodes: [{id: 1, type: NOPE}]\n"
    write_checkpoint(path, {k: v for k, v in state.items() if k not in ("format", "version")},
                     graphs)
    with pytest.raises(CheckpointError, match=r"key 'genomes\[2\]': graph does not load: "
                                              r".*unknown node type 'NOPE'"):
        Sabre.from_checkpoint(path)


def test_damaged_files_and_old_pickles_are_told_apart(tmp_path):
    _, path = _run(tmp_path)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])  # truncated, as by a full disk
    with pytest.raises(CheckpointError, match="damaged") as info:
        Sabre.from_checkpoint(path)
    assert info.value.damaged
    path.write_bytes(b"\x00" * 100)
    with pytest.raises(CheckpointError, match="damaged") as info:
        Sabre.from_checkpoint(path)
    assert info.value.damaged
    old = tmp_path / "old.ckpt"
    old.write_bytes(pickle.dumps({"format": "sabre-checkpoint", "version": 1}, protocol=5))
    with pytest.raises(CheckpointError, match="pickle checkpoint .* not loaded") as info:
        Sabre.from_checkpoint(old)
    assert not info.value.damaged
    other = tmp_path / "other.zip"
    with zipfile.ZipFile(other, "w") as archive:
        archive.writestr("checkpoint.json", json.dumps({"format": "something else"}))
    with pytest.raises(CheckpointError, match="not a SABRE checkpoint"):
        Sabre.from_checkpoint(other)


def test_a_member_past_the_size_limit_is_refused(tmp_path, monkeypatch):
    import sabre.checkpoint

    _, path = _run(tmp_path, generations=1)
    monkeypatch.setattr(sabre.checkpoint, "MAX_MEMBER_BYTES", 1000)
    with pytest.raises(CheckpointError, match="more than the limit of 1000"):
        Sabre.from_checkpoint(path)


def _module_graph(folder: Path) -> Path:
    """A parent graph whose SUBGRAPH child declares a parameter (so SABRE edits the child)."""
    (folder / "gain.yml").write_text(
        "nodes:\n"
        "- {id: 1, type: INPUT, name: x}\n"
        "- {id: 2, type: PIPE, name: g, inputs: [{name: in1, type: SUM, bias: 0.3, default: 0}]}\n"
        "- {id: 3, type: OUTPUT, name: y}\n"
        "edges:\n"
        "- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1}\n"
        "- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 1}\n"
        "parameters:\n"
        "  g.in1.bias: {lower: -1.0, upper: 1.0, description: gain offset}\n")
    (folder / "parent.yml").write_text(
        "nodes:\n"
        "- {id: 1, type: INPUT, name: phase}\n"
        "- {id: 2, type: SUBGRAPH, name: S, subgraph_name: gain.yml}\n"
        "- {id: 3, type: OUTPUT, name: q}\n"
        "edges:\n"
        "- {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 1}\n"
        "- {fromNodeId: 2, fromNodeOutputIdx: 0, toNodeId: 3, toNodeInputIdx: 0, weight: 0.5}\n")
    return folder / "parent.yml"


def test_sub_graphs_come_from_the_checkpoint_not_from_files_edited_since(tmp_path):
    graph = bagel.load_graph(_module_graph(tmp_path))
    path = tmp_path / "run.ckpt"
    settings = {"seed": 2, "population_size": 6, "max_generations": 2,
                "checkpoint": {"path": str(path)}}
    sabre = Sabre(settings, graph)
    sabre.run(InProcessEvaluator(two_kernel_task()))
    children = [g.graph.node_by_name("S").subgraph for g in sabre.population]
    assert len({c.nodes[1].inputs[0].bias for c in children}) > 1  # SABRE changed the child
    gain = tmp_path / "gain.yml"
    gain.write_text(gain.read_text().replace("bias: 0.3", "bias: 0.9"))  # edited after the run
    restored = Sabre.from_checkpoint(path)
    assert [g.graph.node_by_name("S").subgraph for g in restored.population] == children
    assert restored.template.graph == sabre.template.graph
    assert state_summary(restored) == state_summary(sabre)


def test_leftover_temporary_files_are_removed(tmp_path):
    (tmp_path / ".gen_0003.zip.abc123.tmp").write_bytes(b"half")
    (tmp_path / ".other.tmp").write_bytes(b"")
    (tmp_path / "gen_0002.zip").write_bytes(b"kept")
    removed = remove_temporaries(tmp_path, prefix="gen_")
    assert [p.name for p in removed] == [".gen_0003.zip.abc123.tmp"]
    assert sorted(p.name for p in tmp_path.iterdir()) == [".other.tmp", "gen_0002.zip"]
