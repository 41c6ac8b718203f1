"""Finding and loading the graph a SABRE run starts from."""

from __future__ import annotations

from pathlib import Path

from bagel.yamltext import YamlError, expand_user

from .config import SabreConfig
from .errors import SabreConfigError

__all__ = ["resolve_graph_path", "load_initial_graph"]


def resolve_graph_path(name: str, config_file: str | None = None) -> Path:
    """Locate ``initial_graph``: as given if absolute, else next to the config file,
    then in the current folder, then in the shipped ``graphs/`` folder.

    Raises
    ------
    SabreConfigError
        If no candidate exists (the message lists where it looked).
    """
    try:
        path = expand_user(name, name)
    except YamlError as exc:  # ~user without a home folder
        raise SabreConfigError(exc.problem, key="initial_graph", file=config_file) from None
    if path.is_absolute():
        candidates = [path]
    else:
        candidates = []
        if config_file is not None:
            candidates.append(Path(config_file).resolve().parent / path)
        candidates.append(Path.cwd() / path)
        try:
            from bolero_data import graphs_dir

            candidates.append(graphs_dir() / path)
        except (ImportError, FileNotFoundError):
            pass
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    raise SabreConfigError(f"graph file {name!r} not found (looked in "
                           f"{', '.join(str(c.parent) for c in candidates)})",
                           key="initial_graph", file=config_file)


def load_initial_graph(config: SabreConfig):
    """Load ``config.initial_graph`` as a :class:`bagel.Graph`.

    Raises
    ------
    SabreConfigError
        If no initial graph is configured or the file is not found.
    bagel.BagelError
        If the graph file is invalid.
    """
    import bagel

    if config.initial_graph is None:
        raise SabreConfigError("no initial graph: set initial_graph in the config or pass a "
                               "graph", key="initial_graph", file=config.source)
    return bagel.load_graph(resolve_graph_path(config.initial_graph, config.source))
