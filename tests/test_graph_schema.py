"""The JSON Schema of the graph file: in step with the engine, accepts real graphs, rejects bad ones."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

import bagel
from bagel.schema import check_against_schema, load_schema, schema_modeline, schema_path

ROOT = Path(__file__).resolve().parent.parent
GRAPH_FILES = sorted((ROOT / "examples" / "graphs").glob("*.yml")) + sorted(
    (ROOT / "graphs").rglob("*.yml"))


def test_schema_file_is_json_of_draft_2020_12():
    data = json.loads(schema_path().read_text(encoding="utf-8"))
    assert data["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert load_schema() == data
    assert load_schema() is not load_schema()  # callers may edit their copy


def test_schema_lists_exactly_the_engine_types():
    defs = load_schema()["$defs"]
    assert defs["nodeType"]["enum"] == list(bagel.NODE_TYPES)
    assert defs["mergeType"]["enum"] == list(bagel.MERGE_TYPES)


def test_schema_knows_every_key_the_writer_writes():
    """Keys of a saved graph are all described (so an editor can offer them)."""
    defs = load_schema()["$defs"]
    text = bagel.load_graph(ROOT / "examples" / "graphs" / "sine_oscillator.yml").to_yaml_string()
    data = yaml.safe_load(text)
    for node in data["nodes"]:
        assert set(node) <= set(defs["node"]["properties"])
        for port in node.get("inputs", []):
            assert set(port) <= set(defs["inputPort"]["properties"])
    for edge in data["edges"]:
        assert set(edge) <= set(defs["edge"]["properties"])
    for spec in data["parameters"].values():
        assert set(spec) <= set(defs["parameter"]["properties"])


def test_modeline_points_at_the_schema_file():
    line = schema_modeline()
    assert line.startswith("# yaml-language-server: $schema=file://")
    assert line.endswith("graph.schema.json")
    assert schema_path().is_file()


# ------------------------------------------------------------ with jsonschema installed
@pytest.fixture(scope="module")
def validator():
    jsonschema = pytest.importorskip("jsonschema")
    schema = load_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_there_are_graph_files_to_check():
    assert len(GRAPH_FILES) >= 4


@pytest.mark.parametrize("path", GRAPH_FILES, ids=lambda p: str(p.relative_to(ROOT)))
def test_shipped_and_example_graphs_match_the_schema(validator, path):
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    errors = [e.message for e in validator.iter_errors(data)]
    assert errors == []
    # the writer's output matches too
    saved = yaml.safe_load(bagel.load_graph(path).to_yaml_string())
    assert [e.message for e in validator.iter_errors(saved)] == []


GOOD = """
nodes:
  - {id: 1, name: x, type: INPUT, inputs: {type: SUM, bias: 0, default: 0}}
  - {id: 2, type: ">0", inputs: [{type: MIN, bias: "1.5"}, {name: a}, {}]}
  - {id: 3, name: y, type: OUTPUT}
edges:
  - {fromNodeId: 1, fromNodeOutputIdx: 0, toNodeId: 2, toNodeInputIdx: 0, weight: 0.5}
  - {fromNodeId: 2, toNode: y, toNodeInput: in1, weight: nan, ignore_for_sort: 1}
parameters:
  "node_2.in_00000.bias": {lower: -inf, upper: 3}
  "x.in_00000.default":
"""


def test_a_graph_using_every_form_matches(validator):
    data = yaml.safe_load(GOOD)
    assert [e.message for e in validator.iter_errors(data)] == []
    bagel.Graph.from_yaml_string(GOOD)  # and the engine agrees


BAD = {
    "no nodes": "edges: []",
    "nodes not a list": "nodes: {a: 1}",
    "unknown node type": "nodes: [{id: 1, type: PIPEE}]",
    "missing node type": "nodes: [{id: 1, name: a}]",
    "unknown merge": "nodes: [{id: 1, type: PIPE, inputs: [{type: AVERAGE}]}]",
    "negative id": "nodes: [{id: -1, type: PIPE}]",
    "bias not a number": "nodes: [{id: 1, type: PIPE, inputs: [{bias: abc}]}]",
    "subgraph without file": "nodes: [{id: 1, type: SUBGRAPH}]",
    "extern without name": "nodes: [{id: 1, type: EXTERN}]",
    "edge without source": "nodes: [{id: 1, type: PIPE}]\nedges: [{toNodeId: 1}]",
    "edge with both source styles":
        "nodes: [{id: 1, name: a, type: PIPE}]\nedges: [{fromNodeId: 1, fromNode: a, toNodeId: 1}]",
    "edge with both port styles": "nodes: [{id: 1, type: PIPE}]\n"
        "edges: [{fromNodeId: 1, toNodeId: 1, toNodeInputIdx: 0, toNodeInput: in1}]",
    "weight not a number": "nodes: [{id: 1, type: PIPE}]\n"
        "edges: [{fromNodeId: 1, toNodeId: 1, weight: heavy}]",
    "ignore_for_sort as boolean": "nodes: [{id: 1, type: PIPE}]\n"
        "edges: [{fromNodeId: 1, toNodeId: 1, ignore_for_sort: true}]",
    "unknown parameter key": "nodes: [{id: 1, type: PIPE}]\n"
        "parameters: {'node_1.in1.bias': {low: 0}}",
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_graphs_are_rejected_by_schema_and_engine(validator, case):
    data = yaml.safe_load(BAD[case])
    assert list(validator.iter_errors(data)), f"schema accepts: {case}"
    with pytest.raises(bagel.BagelError):
        bagel.Graph.from_yaml_string(BAD[case])


def test_check_against_schema_names_the_place(validator):
    data = yaml.safe_load("nodes: [{id: 1, type: PIPE}, {id: 2, type: SINUS}]")
    with pytest.raises(bagel.BagelError, match=r"^my\.yml: nodes/1/type: 'SINUS' is not one of"):
        check_against_schema(data, "my.yml")
    check_against_schema(yaml.safe_load(GOOD))


# --------------------------------------------------------- docs/graph-format.md examples
DOC = ROOT / "docs" / "graph-format.md"
EXAMPLES = ROOT / "examples" / "graphs"


def _doc_graphs() -> list[str]:
    """The complete graphs among the doc's yaml code blocks."""
    import re

    blocks = re.findall(r"```yaml\n(.*?)```", DOC.read_text(encoding="utf-8"), re.DOTALL)
    return [b for b in blocks if isinstance(yaml.safe_load(b), dict) and "nodes" in yaml.safe_load(b)]


def test_doc_graphs_load_and_match_the_schema():
    jsonschema = pytest.importorskip("jsonschema")
    graphs = _doc_graphs()
    assert len(graphs) >= 7
    validator = jsonschema.Draft202012Validator(load_schema())
    for text in graphs:
        bagel.Graph.from_yaml_string(text, base_dir=EXAMPLES, source="graph-format.md")
        assert [e.message for e in validator.iter_errors(yaml.safe_load(text))] == []


def test_doc_examples_are_the_example_files():
    loaded = [bagel.Graph.from_yaml_string(t, base_dir=EXAMPLES) for t in _doc_graphs()]
    for name in ("accumulator.yml", "accumulator_ids.yml", "loop_order_a.yml",
                 "loop_order_b.yml", "two_legs.yml"):
        assert bagel.load_graph(EXAMPLES / name) in loaded, name


def test_doc_merge_trap_numbers():
    (text,) = [t for t in _doc_graphs() if "WEIGHTED_SUM" in t]
    graph = bagel.Graph.from_yaml_string(text)
    out = graph.compile().step({"a": -3.0, "b": -1.0})
    assert dict(zip(graph.output_names, out.tolist(), strict=True)) == {
        "m": -1.0, "r": 0.0, "p": 0.0, "w": -0.5, "d": 3.0}


def test_doc_parameter_block_is_the_sine_oscillators():
    text = DOC.read_text(encoding="utf-8")
    declared = bagel.load_graph(EXAMPLES / "sine_oscillator.yml").parameters
    for name, spec in declared.items():
        assert f'"{name}": {{lower: {spec.lower!r}, upper: {spec.upper!r}' in text
