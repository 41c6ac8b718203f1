"""``bolero graph run``: a graph's per-step inputs from the command line or a CSV file, its
outputs as JSON or CSV.

Input errors name the file, line and column (``in.csv:3: column 'x': 'a' is not a number``)
and list close matches of a misspelt input name.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np

from bagel import BagelError, Graph
from bagel.errors import did_you_mean

__all__ = ["run_graph", "input_matrix", "outputs_json", "write_outputs_csv"]


def run_graph(graph: Graph, assignments: list[str], csv_path: Path | None, steps: int | None,
              backend: str = "compiled") -> tuple[np.ndarray, list[str]]:
    """Run ``graph`` from reset with the inputs of :func:`input_matrix`.

    Returns
    -------
    values : array, shape (steps, n_outputs)
        The outputs in ``graph.output_names`` order.
    missing : list of str
        The inputs given neither as constant nor as CSV column (they are 0).
    """
    matrix, missing = input_matrix(graph, assignments, csv_path, steps)
    return graph.compile(backend=backend).run(matrix), missing


def _unknown_input(name: str, graph: Graph, where: str) -> Exception:
    known = ", ".join(graph.input_names) or "none"
    return BagelError(f"{where}unknown graph input {name!r}"
                      f"{did_you_mean(name, graph.input_names)} (inputs: {known})")


def _parse_assignments(graph: Graph, items: list[str]) -> dict[str, float]:
    """``["x=1", "y=nan"]`` -> ``{"x": 1.0, "y": nan}``, checking the names."""
    out: dict[str, float] = {}
    for item in items:
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise BagelError(f"--input expects NAME=VALUE, got {item!r}")
        if name not in graph.input_names:
            raise _unknown_input(name, graph, "--input: ")
        if name in out:
            raise BagelError(f"--input: graph input {name!r} given twice")
        try:
            out[name] = float(text)
        except ValueError:
            raise BagelError(f"--input {name}: {text!r} is not a number") from None
    return out


def _read_input_csv(graph: Graph, path: Path) -> tuple[list[str], np.ndarray]:
    """Read a CSV of input values: header of input names, one row of numbers per step.

    Returns
    -------
    names : list of str
        The header, each a graph input.
    values : array, shape (n_rows, len(names))
    """
    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise BagelError(f"{path}:1: empty CSV file (expected a header of input names)")
            names = [h.strip() for h in header]
            for col, name in enumerate(names, start=1):
                if name not in graph.input_names:
                    raise _unknown_input(name, graph, f"{path}:1: column {col}: ")
                if names.index(name) != col - 1:
                    raise BagelError(f"{path}:1: column {col}: input {name!r} appears twice")
            rows = []
            for row in reader:
                if not any(cell.strip() for cell in row):
                    continue  # blank line
                line = reader.line_num
                if len(row) != len(names):
                    raise BagelError(f"{path}:{line}: expected {len(names)} values, got {len(row)}")
                try:
                    rows.append([float(cell) for cell in row])
                except ValueError:
                    bad = next(c for c in row if not _is_float(c))
                    col = row.index(bad)
                    raise BagelError(f"{path}:{line}: column {names[col]!r}: {bad.strip()!r} is "
                                     "not a number") from None
    except UnicodeDecodeError as exc:
        raise BagelError(f"{path}: not a UTF-8 text file ({exc.reason})") from None
    except OSError as exc:
        raise BagelError(f"{path}: cannot read input CSV: {exc.strerror or exc}") from None
    return names, np.array(rows, dtype=float).reshape(len(rows), len(names))


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def input_matrix(graph: Graph, assignments: list[str], csv_path: Path | None,
                 steps: int | None) -> tuple[np.ndarray, list[str]]:
    """Build the per-step input values of ``bolero graph run``.

    Parameters
    ----------
    graph : Graph
        The graph to run.
    assignments : list of str
        ``NAME=VALUE`` constants.
    csv_path : Path or None
        CSV with a header of input names and one row per step.
    steps : int or None
        Number of steps (default: the CSV's rows, else 1); at most the CSV's rows.

    Returns
    -------
    inputs : array, shape (steps, n_inputs)
        Values in ``graph.input_names`` order; 0 where not given.
    missing : list of str
        The inputs given neither as constant nor as CSV column.
    """
    constants = _parse_assignments(graph, assignments)
    columns: list[str] = []
    table = None
    if csv_path is not None:
        columns, table = _read_input_csv(graph, csv_path)
        both = [n for n in columns if n in constants]
        if both:
            raise BagelError(f"graph input {both[0]!r} is given by both --input and {csv_path}")
        if steps is None:
            steps = len(table)
        if len(table) < steps:
            raise BagelError(f"{csv_path}: has {len(table)} rows of inputs, --steps asks for "
                             f"{steps}")
        if steps == 0:
            raise BagelError(f"{csv_path}: no rows of input values")
    steps = 1 if steps is None else steps
    matrix = np.zeros((steps, len(graph.input_names)))
    col = {n: i for i, n in enumerate(graph.input_names)}
    for name, value in constants.items():
        matrix[:, col[name]] = value
    for j, name in enumerate(columns):
        matrix[:, col[name]] = table[:steps, j]
    missing = [n for n in graph.input_names if n not in constants and n not in columns]
    return matrix, missing


def outputs_json(names: list[str], values: np.ndarray) -> str:
    """``{"outputs": [names], "values": [[one list per step]]}`` with repr-exact floats.

    NaN and infinities are written as ``NaN``, ``Infinity`` and ``-Infinity`` (Python's
    ``json`` default; not strict JSON).
    """
    return json.dumps({"outputs": list(names), "values": values.tolist()})


def write_outputs_csv(path: Path, names: list[str], values: np.ndarray) -> None:
    """Write a CSV: header of output names, one row per step, repr-exact floats."""
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        writer.writerows([repr(float(v)) for v in row] for row in values)
