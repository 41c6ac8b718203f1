"""The one line-tracking YAML loader (bagel.yamltext): safe, bounded, strict, with lines."""

from __future__ import annotations

import time

import pytest
import yaml

import bagel
from bagel import yamltext
from bagel.limits import MAX_YAML_DEPTH, MAX_YAML_VALUES
from bagel.yamltext import YamlError, key_lines, load_yaml, load_yaml_file, read_yaml_file

GRAPH = """\
nodes:
- {id: 1, type: INPUT, name: x}
- {id: 2, type: OUTPUT, name: y}
edges:
- {fromNodeId: 1, toNodeId: 2, weight: 1}
"""


@pytest.mark.parametrize("text, line", [
    ("a: 1\nb: !!python/object/apply:os.system ['id > pwned']\n", 2),
    ("a: !foo 3\n", 1),
    ("a:\n  - !!str 5\n", 2),
    ("a: !!python/name:os.system {}\n", 1),
])
def test_tags_are_errors_with_the_line(text, line, tmp_path):
    with pytest.raises(YamlError, match=rf"^c\.yml:{line}: YAML tag '.*' is not allowed") as info:
        load_yaml(text, "c.yml")
    assert info.value.line == line and not (tmp_path / "pwned").exists()


def test_a_tag_in_a_kept_graph_key_is_an_error_not_a_constructor_error(tmp_path):
    (tmp_path / "g.yml").write_text(GRAPH + "notes: !!python/object:os.system {}\n")
    with pytest.raises(bagel.BagelError, match=r"g\.yml:6: YAML tag 'tag:yaml.org,2002:python/"
                                               r"object:os.system' is not allowed"):
        bagel.load_graph(tmp_path / "g.yml")


def test_alias_bomb_stops_early():
    levels = ["a: &a [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 9):
        prev, name = chr(96 + i), chr(97 + i)
        levels.append(f"{name}: &{name} [" + ", ".join([f"*{prev}"] * 10) + "]")
    start = time.perf_counter()
    with pytest.raises(YamlError, match=rf"expands to more than {MAX_YAML_VALUES} YAML values"):
        load_yaml("\n".join(levels) + "\n", "bomb.yml")
    assert time.perf_counter() - start < 1.0
    data, _ = load_yaml("a: &a [1, 2]\nb: *a\n", "ok.yml")  # a plain alias is fine
    assert data == {"a": [1, 2], "b": [1, 2]} and data["a"] is not data["b"]


def test_duplicate_keys_name_the_line_and_the_key():
    text = "Environment:\n  MaxTime: 30\n  EvaluationCountdown: 2\n  MaxTime: 10\n"
    with pytest.raises(YamlError, match=r"^cfg\.yml:4: duplicate key 'MaxTime' \(first at line "
                                        r"2\)$"):
        load_yaml(text, "cfg.yml")


@pytest.mark.parametrize("text, pattern", [
    ("a: 1\n<<: {b: 2}\n", r"^c\.yml:2: YAML merge keys \('<<'\) are not supported"),
    ("a: 1\n---\nb: 2\n", r"^c\.yml:2: more than one YAML document"),
    ("? [1, 2]\n: x\n", r"^c\.yml:1: mapping keys must be plain values"),
    ("a: [1, 2\n", r"^c\.yml:2: YAML syntax error"),
    ("a: &x [*x]\n", r"^c\.yml:1: alias \*x refers to a list or mapping that contains it"),
    ("a: *nothing\n", r"^c\.yml:1: alias \*nothing has no anchor &nothing before it"),
    ("[" * (MAX_YAML_DEPTH + 1) + "]" * (MAX_YAML_DEPTH + 1) + "\n",
     rf"^c\.yml:1: lists and mappings nested more than {MAX_YAML_DEPTH} deep"),
])
def test_strictness(text, pattern):
    with pytest.raises(YamlError, match=pattern):
        load_yaml(text, "c.yml")


def test_same_data_as_safe_load_and_the_line_of_every_key(root):
    path = root / "sabre" / "default_sabre.yml"
    data, lines = load_yaml_file(path)
    assert data == yaml.safe_load(path.read_text())
    text = path.read_text().splitlines()
    for key_path, line in lines.items():
        if isinstance(key_path[-1], str):
            assert key_path[-1] in text[line - 1], (key_path, line)
    _, lines = load_yaml("a:\n  b: [x, {c: 1}]\nd: 2\n", "t.yml")
    assert lines == {("a",): 1, ("a", "b"): 2, ("a", "b", 0): 2, ("a", "b", 1): 2,
                     ("a", "b", 1, "c"): 2, ("d",): 3}
    assert load_yaml("", "empty.yml") == (None, {})
    assert key_lines(yamltext.compose("- 1\n- 2\n", "l.yml")) == {(0,): 1, (1,): 2}


@pytest.mark.parametrize("make, pattern", [
    (lambda d: d / "missing.yml", r"missing\.yml: file not found$"),
    (lambda d: d, r": is a folder, not a file$"),
    (lambda d: d / ("x" * 5000 + ".yml"), r": file name too long \(\d+ characters\)$"),
    (lambda d: "~nosuchuser_bagel/x.yml", r"^~nosuchuser_bagel/x\.yml: cannot expand "
                                          r"'~nosuchuser_bagel': no home folder for user"),
])
def test_file_errors_are_one_clean_line(tmp_path, make, pattern):
    with pytest.raises(YamlError, match=pattern) as info:
        read_yaml_file(make(tmp_path))
    assert "\n" not in str(info.value)
    with pytest.raises(bagel.BagelError, match=pattern):
        bagel.load_graph(make(tmp_path))


def test_binary_and_oversized_files(tmp_path):
    binary = tmp_path / "b.yml"
    binary.write_bytes(b"nodes:\n- \xff\xfe\n")
    with pytest.raises(YamlError, match=r"b\.yml:2: not a UTF-8 text file \(byte 0xff\)"):
        read_yaml_file(binary)
    big = tmp_path / "big.yml"
    with open(big, "wb") as fh:
        fh.truncate(50 * 2**20)  # 50 MB, sparse: rejected before anything is read
    with pytest.raises(YamlError, match=r"big\.yml: file is 52428800 bytes, more than the limit"):
        bagel.load_graph(big)


def test_a_big_description_loads_in_linear_time(tmp_path):
    # a kept key holding 4 MB of text: once quadratic (136 s for 50 MB), now one pass
    path = tmp_path / "g.yml"
    path.write_text(GRAPH + 'descriptions: "' + "a b " * 1_000_000 + '"\n')
    start = time.perf_counter()
    g = bagel.load_graph(path)
    assert len(g.extra["descriptions"]) == 4_000_000
    assert time.perf_counter() - start < 5.0
