"""The ``--dask`` value: ``local:N`` or a scheduler address (checked without importing Dask)."""

from __future__ import annotations

import re

from .errors import ParallelError

__all__ = ["parse_dask_address"]

_LOCAL = re.compile(r"local:(\d+)")
_REMOTE = re.compile(r"(tcp|tls|ucx|ws|wss)://[^\s/:]+:\d+")


def parse_dask_address(address: str) -> tuple[str, int | None]:
    """Check a ``--dask`` value.

    Parameters
    ----------
    address : str
        ``local:N`` (start a LocalCluster of N worker processes) or a
        scheduler address such as ``tcp://HOST:PORT``.

    Returns
    -------
    kind : {"local", "remote"}
    n_workers : int or None
        N for ``local:N``.
    """
    text = address.strip()
    if match := _LOCAL.fullmatch(text):
        n = int(match.group(1))
        if n < 1:
            raise ParallelError(f"--dask {address!r}: a local cluster needs at least 1 worker")
        return "local", n
    if _REMOTE.fullmatch(text):
        return "remote", None
    raise ParallelError(
        f"--dask {address!r} is neither 'local:N' (e.g. local:4) nor a scheduler address "
        "'tcp://HOST:PORT' (e.g. tcp://10.0.0.5:8786)"
    )
