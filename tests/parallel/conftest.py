"""Fixtures of the back-end tests."""

from __future__ import annotations

import pytest


@pytest.fixture
def batch():
    """Twelve numeric candidates with their own seeds."""
    candidates = [float(c) for c in range(12)]
    seeds = [1000 + 7 * c for c in range(12)]
    return candidates, seeds


@pytest.fixture(scope="session")
def cluster():
    """A ``local:2`` Dask evaluator, started once; its client serves the other Dask evaluators."""
    from bolero_core.parallel import DaskEvaluator
    from bolero_core.parallel.testing import QuadraticTask

    with DaskEvaluator(QuadraticTask(), "local:2") as owner:
        yield owner


@pytest.fixture
def client(cluster):
    """The session cluster's client, given back with both workers alive."""
    yield cluster.client
    cluster.client.wait_for_workers(2, timeout=60)
