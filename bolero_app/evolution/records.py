"""CSV logs of a run that grow by one generation at a time and can be cut back on resume.

Each log keeps a fixed header (the columns of the first rows; a later row with new
keys rewrites the file with the wider header) and is flushed after every
generation, so an interrupted run leaves complete rows. :meth:`CsvLog.truncate`
drops the rows of generations a resumed run will compute again.
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

__all__ = ["CsvLog", "format_value"]


def format_value(value: Any) -> str:
    """A CSV cell: floats as shortest round-trip text (``nan``/``inf`` kept), bools as 0/1."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, float):  # numpy float64 too (a float subclass)
        if math.isnan(value):
            return "nan"
        return repr(float(value))
    if isinstance(value, int):
        return str(int(value))
    if hasattr(value, "item") and callable(value.item):  # numpy scalars
        return format_value(value.item())
    return "" if value is None else str(value)


class CsvLog:
    """An append-only CSV file with a ``generation`` column.

    Parameters
    ----------
    path : Path
        The file (created with the first rows).
    first_columns : sequence of str
        Columns that always come first, in this order (``generation`` among them).

    Attributes
    ----------
    columns : list of str
        The header in use (empty before the first write).
    """

    def __init__(self, path: Path, first_columns: Sequence[str]) -> None:
        self.path = Path(path)
        self.first_columns = list(first_columns)
        self.columns: list[str] = []
        if self.path.is_file():
            with self.path.open(newline="", encoding="utf-8") as f:
                self.columns = next(csv.reader(f), [])

    def _rows(self) -> list[dict[str, str]]:
        if not self.path.is_file():
            return []
        with self.path.open(newline="", encoding="utf-8") as f:
            return list(csv.DictReader(f))

    def _rewrite(self, rows: Iterable[Mapping[str, Any]]) -> None:
        text = io.StringIO()
        writer = csv.DictWriter(text, fieldnames=self.columns, extrasaction="ignore", restval="")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: row[k] if isinstance(row[k], str) else format_value(row[k])
                             for k in row})
        tmp = self.path.with_name(f".{self.path.name}.tmp")
        tmp.write_text(text.getvalue(), encoding="utf-8")
        os.replace(tmp, self.path)

    def append(self, rows: Sequence[Mapping[str, Any]]) -> None:
        """Add rows (dicts of column to value); unknown keys widen the header."""
        if not rows:
            return
        keys = list(self.columns) or list(self.first_columns)
        for row in rows:
            keys += [k for k in row if k not in keys]
        if keys != self.columns:
            old = self._rows()
            self.columns = keys
            self._rewrite(old)
        with self.path.open("a", newline="", encoding="utf-8") as f:
            writer = csv.DictWriter(f, fieldnames=self.columns, extrasaction="ignore", restval="")
            for row in rows:
                writer.writerow({k: format_value(v) for k, v in row.items()})
            f.flush()
            os.fsync(f.fileno())

    def truncate(self, generations: int) -> int:
        """Keep only rows with ``generation < generations``; return the number kept."""
        if not self.path.is_file():
            return 0
        kept = [r for r in self._rows() if int(r["generation"]) < generations]
        self._rewrite(kept)
        return len(kept)

    def replace_all(self, rows: Sequence[Mapping[str, Any]]) -> None:
        """Write the whole file anew from ``rows``."""
        keys = list(self.first_columns)
        for row in rows:
            keys += [k for k in row if k not in keys]
        self.columns = keys
        self._rewrite(rows)
