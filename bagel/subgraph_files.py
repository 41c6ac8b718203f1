"""Where the files named by ``subgraph_name`` are looked up, and which ones may be read.

A graph file names its sub-graph files; a file from someone else must not make the loader
open ``/etc/shadow`` or ``../../home/you/.ssh/id_rsa``, nor tell its author whether such a
file exists. So sub-graph files are confined to *allowed folders* (each with everything
below it):

- the folder of the top-level graph file (for text: the ``base_dir`` given, if any),
- the shipped graph library (``graphs/`` with ``graphs/lib/``, from :mod:`bolero_data`),
- the folders of ``search_path`` and ``allowed_dirs`` given to :func:`bagel.load_graph`
  (``allowed_dirs`` is the explicit option that allows other folders).

A name is tried relative to the including file's folder, then in each ``search_path``
folder, then in the shipped ``graphs/`` and ``graphs/lib/``; absolute names and ``~`` are
tried as they are. Every candidate is resolved (``..`` and symbolic links included) and
skipped unless it lies inside an allowed folder, *before* anything is asked of the file
system about it, so an error never depends on whether an outside file exists: a name that
leads outside somewhere, with no file inside, is "outside the allowed folders"; otherwise
it is "not found".
"""

from __future__ import annotations

import os
from pathlib import Path

from .errors import BagelError
from .yamltext import YamlError, expand_user

__all__ = ["SubgraphFiles", "shipped_graph_folders"]


def shipped_graph_folders() -> list[Path]:
    """The shipped ``graphs/`` and ``graphs/lib/`` folders (empty without :mod:`bolero_data`)."""
    try:
        from bolero_data import graphs_dir

        root = graphs_dir()
    except (ImportError, FileNotFoundError):
        return []
    return [root, root / "lib"]


def _real(p: Path) -> Path:
    try:
        return p.resolve()
    except (OSError, RuntimeError):  # a symlink loop, a name too long
        return Path(os.path.abspath(p))


class SubgraphFiles:
    """The lookup and the allowed folders of one load (see the module docstring).

    Parameters
    ----------
    base_dir : path or None
        Folder of the top-level graph (its tree is allowed).
    search_path : list of path
        Extra folders searched (and allowed).
    allowed_dirs : list of path
        Extra folders allowed (for absolute names or names with ``..``).
    """

    def __init__(self, base_dir: str | os.PathLike | None,
                 search_path: list[str | os.PathLike] | None = None,
                 allowed_dirs: list[str | os.PathLike] | None = None) -> None:
        shipped = shipped_graph_folders()
        self.search_path = [Path(p) for p in (search_path or [])] + shipped
        roots = [Path(p) for p in (search_path or []) + (allowed_dirs or [])] + shipped[:1]
        if base_dir is not None:
            roots.insert(0, Path(base_dir))
        self.roots = [_real(r) for r in roots]

    def allowed(self, path: Path) -> bool:
        """Whether ``path`` (resolved) lies inside an allowed folder."""
        return any(path == r or path.is_relative_to(r) for r in self.roots)

    def resolve(self, name: str, including_dir: Path | None) -> Path:
        """The real path of sub-graph file ``name`` named in a file of ``including_dir``.

        Raises
        ------
        BagelError
            Without a file prefix (the caller adds ``file:line: node``): not found in the
            allowed folders, or outside them.
        """
        try:
            path = expand_user(name, name)
        except YamlError as exc:
            raise BagelError(f"sub-graph file {name!r}: {exc.problem}") from None
        if path.is_absolute():
            candidates = [path]
        else:
            candidates = ([including_dir / path] if including_dir is not None else [])
            candidates += [d / path for d in self.search_path]
        reals = [_real(c) for c in candidates]
        inside = [c for c in reals if self.allowed(c)]
        for real in inside:
            try:
                if real.is_file():
                    return real
            except OSError:
                continue
        if len(inside) < len(reals):  # the name leads outside somewhere, and nothing inside
            raise BagelError(f"sub-graph file {name!r} is outside the allowed folders (the "
                             "graph's own folder tree and the shipped graph library; allow "
                             "others with allowed_dirs=[...] or --allow-dir)")
        searched = ", ".join(dict.fromkeys(str(c.parent) for c in inside))
        raise BagelError(f"sub-graph file {name!r} not found (searched {searched})")
