"""BOLeRo's ``bolero.utils.ranking_svm``: the ranking SVM of ACM-ES with BOLeRo's constructor."""

from __future__ import annotations

from bolero_core.optimizer.ranking_svm import RankingSVM as _RankingSVM

__all__ = ["RankingSVM"]


class RankingSVM(_RankingSVM):
    """:class:`bolero_core.optimizer.ranking_svm.RankingSVM` with BOLeRo's arguments.

    Parameters
    ----------
    n_iter : int, optional (default: -1)
        BOLeRo's number of coordinate-descent iterations. Ours solves the dual
        exactly, so it needs none; the value is kept as an attribute only.
    epsilon, c_base, c_pow : float, optional
        As in :class:`bolero_core.optimizer.ranking_svm.RankingSVM`.
    random_state : int, Generator or RandomState, optional
        BOLeRo's seed of the iteration order; the exact solver draws no random
        numbers, so the fit does not depend on it.
    """

    def __init__(self, n_iter: int = -1, epsilon: float = 1.0, c_base: float = 6.0,
                 c_pow: float = 2.0, random_state=None) -> None:
        super().__init__(epsilon=epsilon, c_base=c_base, c_pow=c_pow)
        self.n_iter = n_iter
        self.random_state = random_state
