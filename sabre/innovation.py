"""The innovation registry shared by a population (NEAT's historical markings).

Every structural gene (a node or an edge of the top-level graph) gets an integer
innovation id from the registry. The id is a function of what the gene *is*, not of
who created it: the same edge, or the same split of the same edge, gets the same id
in any genome, so crossover and the compatibility distance can align genes by id.
"""

from __future__ import annotations

from collections.abc import Hashable

__all__ = ["InnovationRegistry"]


class InnovationRegistry:
    """Hands out innovation ids for structural events, deterministically.

    Keys are plain tuples such as ``("node", name)``, ``("edge", name)``,
    ``("split", edge_name, k)`` or ``("sensor", observation, port, k)`` (the link of a
    sensor gene, :mod:`sabre.sensor_genes`); an id is assigned in the order keys are
    first seen, so a run is reproducible from its seed.

    Attributes
    ----------
    next_id : int
        The id the next new key gets.
    initial_edges : frozenset of str
        Names of the initial graph's edges (:meth:`mark_initial`; not part of a
        checkpoint, the run sets it from its start graph): an edge that a removed node's
        bridge recreates is the initial graph's gene again, not one SABRE added.
    """

    def __init__(self) -> None:
        self._ids: dict[Hashable, int] = {}
        self.next_id = 0
        self.initial_edges: frozenset[str] = frozenset()

    def mark_initial(self, edge_names: list[str]) -> None:
        """Remember the initial graph's edges (see :attr:`initial_edges`)."""
        self.initial_edges = frozenset(edge_names)

    def get(self, key: Hashable) -> int:
        """Return the id of ``key``, assigning the next free one on first sight."""
        found = self._ids.get(key)
        if found is None:
            found = self.next_id
            self._ids[key] = found
            self.next_id += 1
        return found

    def fresh(self, kind: str) -> int:
        """A new id that no other key has, for an event that is unique by nature.

        Used for genes that two genomes never create identically (a kernel with
        randomly drawn parameters), so they are never mistaken for the same gene.
        """
        return self.get((kind, self.next_id))

    def items(self) -> list[tuple[Hashable, int]]:
        """Every ``(key, id)`` pair, in the order the keys were first seen (for checkpoints)."""
        return list(self._ids.items())

    @classmethod
    def from_items(cls, items: list[tuple[Hashable, int]], next_id: int) -> InnovationRegistry:
        """The registry that :meth:`items` and :attr:`next_id` describe."""
        registry = cls()
        registry._ids = dict(items)
        registry.next_id = int(next_id)
        return registry

    def lookup(self, key: Hashable) -> int | None:
        """Id of ``key``, or ``None`` if it has never been registered."""
        return self._ids.get(key)

    def __len__(self) -> int:
        return len(self._ids)

    def __contains__(self, key: Hashable) -> bool:
        return key in self._ids

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, InnovationRegistry):
            return NotImplemented
        return self._ids == other._ids and self.next_id == other.next_id

    def __repr__(self) -> str:
        return f"InnovationRegistry({len(self)} innovations)"
