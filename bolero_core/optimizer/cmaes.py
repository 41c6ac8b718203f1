"""CMA-ES and its restart variants (IPOP, BIPOP) on top of pycma.

pycma's :class:`cma.CMAEvolutionStrategy` does the adaptation; this module adds
BOLeRo's interface (rewards maximised, one candidate at a time), BOLeRo's stop
criteria and the restart strategies as ask/tell optimizers. pycma is imported
only in :meth:`CMAESOptimizer.init` because importing it pulls in matplotlib.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ._population import PopulationOptimizer
from .validation import check_bounds, check_covariance, check_initial_params, check_random_state

__all__ = [
    "CMAESOptimizer",
    "RestartCMAESOptimizer",
    "IPOPCMAESOptimizer",
    "BIPOPCMAESOptimizer",
    "fmin",
    "cma_types",
]

_EPS = np.finfo(float).eps
# pycma criteria that are budgets rather than convergence tests; budgets are the caller's job
_IGNORED_PYCMA_STOPS = ("maxiter", "maxfevals", "maxstd", "callback")


class _GeneratorRandn:
    """``randn(*shape)`` for pycma drawn from our Generator.

    With a custom ``randn`` pycma leaves numpy's global random state alone.
    """

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


def default_population_size(n_params: int) -> int:
    """Hansen's default population size ``4 + int(3 ln n)``."""
    return 4 + int(3 * np.log(n_params))


class CMAESOptimizer(PopulationOptimizer):
    """Covariance Matrix Adaptation Evolution Strategy (Hansen and Ostermeier, 2001).

    Useful for non-convex, non-separable, ill-conditioned or noisy problems;
    multimodal problems call for a restart strategy (:class:`IPOPCMAESOptimizer`,
    :class:`BIPOPCMAESOptimizer`).

    Parameters
    ----------
    initial_params : array-like, shape (n_params,), optional (default: zeros)
        Initial mean of the search distribution.
    variance : float, optional (default: 1.0)
        Initial exploration variance (step size squared).
    covariance : array-like, shape (n_params,) or (n_params, n_params), optional
        Initial covariance (a diagonal or a full matrix); identity by default.
        The search distribution starts at ``N(initial_params, variance * covariance)``.
    n_samples_per_update : int, optional (default: 4 + int(3 ln n_params))
        Population size: evaluations per update.
    active : bool, optional (default: False)
        Active CMA-ES: also a negative covariance update from the worst samples.
    bounds : array-like, shape (n_params, 2), optional
        Lower (``bounds[:, 0]``) and upper (``bounds[:, 1]``) bounds; every
        candidate lies within them (pycma's ``BoundTransform``).
    maximize : bool, optional (default: True)
        Feedback is a reward (True) or a cost (False).
    min_variance : float, optional (default: 2 eps^2)
        Stop when the largest sampling variance falls below this.
    min_fitness_dist : float, optional (default: 2 eps)
        Stop when the returns of a generation lie closer together than this.
    max_condition : float, optional (default: 1e7)
        Stop when the ratio of the largest to the smallest diagonal entry of the
        covariance exceeds this.
    cma_options : dict, optional
        Further pycma options (``cma.CMAOptions``), e.g. ``{"tolfun": 1e-9}``.
    log_to_stdout : bool, optional (default: False)
        Accepted for BOLeRo compatibility; pycma's output is always silenced.
    random_state : int or numpy.random.Generator, optional
        Seed or generator for sampling.

    Attributes
    ----------
    es_ : cma.CMAEvolutionStrategy
        The pycma strategy of the current run.
    n_samples_per_update_ : int
        Population size in use.
    n_restarts_ : int
        Number of restarts so far (always 0 without a restart strategy).
    """

    def __init__(
        self,
        initial_params=None,
        variance: float = 1.0,
        covariance=None,
        n_samples_per_update: int | None = None,
        active: bool = False,
        bounds=None,
        maximize: bool = True,
        min_variance: float = 2 * _EPS**2,
        min_fitness_dist: float = 2 * _EPS,
        max_condition: float = 1e7,
        cma_options: dict | None = None,
        log_to_stdout: bool = False,
        random_state: int | np.random.Generator | None = None,
    ) -> None:
        self.initial_params = initial_params
        self.variance = variance
        self.covariance = covariance
        self.n_samples_per_update = n_samples_per_update
        self.active = active
        self.bounds = bounds
        self.maximize = maximize
        self.min_variance = min_variance
        self.min_fitness_dist = min_fitness_dist
        self.max_condition = max_condition
        self.cma_options = cma_options
        self.log_to_stdout = log_to_stdout
        self.random_state = random_state

    def init(self, n_params: int) -> None:
        """Prepare for ``n_params`` parameters and sample the first generation."""
        self.x0_ = check_initial_params(self.initial_params, n_params)
        self.cov0_ = check_covariance(self.covariance, n_params)
        self.bounds_ = check_bounds(self.bounds, n_params)
        if not self.variance > 0:
            raise ValueError(f"variance must be positive, got {self.variance}")
        if self.n_samples_per_update is not None and int(self.n_samples_per_update) < 2:
            raise ValueError(f"n_samples_per_update must be at least 2, got {self.n_samples_per_update}")
        self.rng_ = check_random_state(self.random_state)
        self.n_params_ = n_params
        self.n_samples_per_update_ = int(self.n_samples_per_update or default_population_size(n_params))
        self.n_restarts_ = 0
        self.es_ = self._make_strategy(self.n_samples_per_update_, float(self.variance))
        self.run_start_it_ = 0
        self._start(self.x0_)

    def _make_strategy(self, popsize: int, variance: float):
        import cma

        opts = {
            "popsize": popsize,
            "CMA_active": bool(self.active),
            "randn": _GeneratorRandn(self.rng_),
            "seed": np.nan,  # with a custom randn pycma must not touch numpy's global seed
            "verbose": -9,
            "verb_log": 0,  # no outcmaes/ folder
            "verb_disp": 0,
            "maxiter": np.inf,
            "tolconditioncov": np.inf,  # max_condition is the criterion here
        }
        if self.bounds_ is not None:
            opts["bounds"] = [self.bounds_[:, 0].tolist(), self.bounds_[:, 1].tolist()]
        opts.update(self.cma_options or {})
        diag = np.diag(self.cov0_)
        cov_is_diagonal = np.allclose(self.cov0_, np.diag(diag))
        if cov_is_diagonal and np.all(diag > 0):
            opts["CMA_stds"] = np.sqrt(diag).tolist()
        x0 = self.x0_
        if self.bounds_ is not None:  # pycma needs a feasible start; BOLeRo clipped likewise
            x0 = np.clip(x0, self.bounds_[:, 0], self.bounds_[:, 1])
        es = cma.CMAEvolutionStrategy(x0.tolist(), float(np.sqrt(variance)), opts)
        if not cov_is_diagonal or not np.all(diag > 0):
            # a full or degenerate initial covariance goes straight into pycma's sampler
            es.sm.C = self.cov0_ + 1e-300 * np.eye(self.n_params_)
            es.sm.update_now(-1)
        return es

    def _sample_population(self) -> np.ndarray:
        return np.array(self.es_.ask(), dtype=float)

    def _update(self, samples: np.ndarray, rewards: np.ndarray) -> None:
        self.es_.tell(list(samples), (-rewards).tolist())
        if self._wants_restart():
            self._restart()
            self.run_start_it_ = self.it_

    def _wants_restart(self) -> bool:
        return False

    def _restart(self) -> None:
        raise NotImplementedError

    def _mean(self) -> np.ndarray:
        return np.asarray(self.es_.result.xfavorite, dtype=float)

    def stop(self) -> dict[str, float]:
        """Stop criteria that hold now, with their thresholds (empty: keep going).

        BOLeRo's criteria (``min_variance``, ``min_fitness_dist``,
        ``max_condition``, ``nan``) are checked after the first complete
        generation, together with pycma's convergence criteria (``tolfun``,
        ``tolx``, ``tolflatfitness``, ...). Budgets (``maxfevals``) are the
        caller's job.
        """
        self._check_initialised()
        reasons: dict[str, float] = {}
        es = self.es_
        if self.it_ - self.run_start_it_ < self.n_samples_per_update_ or len(self.last_rewards_) == 0:
            return reasons
        variances = es.sigma**2 * np.asarray(es.sm.variances) * _stds_squared(es)
        if not (np.all(np.isfinite(variances)) and np.all(np.isfinite(es.mean))):
            reasons["nan"] = 1.0
            return reasons
        if self.min_variance is not None and np.max(variances) <= self.min_variance:
            reasons["min_variance"] = float(self.min_variance)
        if (self.min_fitness_dist is not None
                and np.ptp(self.last_rewards_) < self.min_fitness_dist):
            reasons["min_fitness_dist"] = float(self.min_fitness_dist)
        if (self.max_condition is not None
                and np.max(variances) > self.max_condition * np.min(variances)):
            reasons["max_condition"] = float(self.max_condition)
        for key, value in es.stop().items():
            if key not in _IGNORED_PYCMA_STOPS:
                reasons[key] = value
        return reasons

    def is_behavior_learning_done(self) -> bool:
        """True when a stop criterion holds (see :meth:`stop`)."""
        return bool(self.stop())


def _stds_squared(es) -> np.ndarray | float:
    """Squared per-coordinate multipliers of a strategy (CMA_stds), or 1."""
    stds = getattr(es, "sigma_vec", None)
    scaling = getattr(stds, "scaling", None)
    if scaling is None:
        return 1.0
    return np.asarray(scaling, dtype=float) ** 2


class RestartCMAESOptimizer(CMAESOptimizer):
    """CMA-ES that restarts from the initial distribution when it converges.

    Takes the same parameters as :class:`CMAESOptimizer`. It never reports that
    learning is done; the budget decides.
    """

    def _wants_restart(self) -> bool:
        return bool(super().stop())

    def _next_run_settings(self) -> tuple[int, float]:
        return self.n_samples_per_update_, float(self.variance)

    def _restart(self) -> None:
        popsize, variance = self._next_run_settings()
        self.n_restarts_ += 1
        self.n_samples_per_update_ = popsize
        self.es_ = self._make_strategy(popsize, variance)

    def stop(self) -> dict[str, float]:
        """Always empty: a restart strategy keeps going until the budget is used."""
        return {}


class IPOPCMAESOptimizer(RestartCMAESOptimizer):
    """CMA-ES with restarts that double the population size (Auger and Hansen, 2005)."""

    def _next_run_settings(self) -> tuple[int, float]:
        return 2 * self.n_samples_per_update_, float(self.variance)


class BIPOPCMAESOptimizer(RestartCMAESOptimizer):
    """BI-population CMA-ES (Hansen, 2009).

    Alternates between a regime of doubling large populations and a regime of
    small populations with a random, smaller initial step size; the regime that
    used fewer evaluations so far runs next.
    """

    def init(self, n_params: int) -> None:
        super().init(n_params)
        self.n_samples_default_ = self.n_samples_per_update_
        self.n_samples_large_ = self.n_samples_default_
        self.n_evals_large_ = 0
        self.n_evals_small_ = 0
        self.large_regime_: bool | None = None
        self.n_large_restarts_ = 0

    def _next_run_settings(self) -> tuple[int, float]:
        used = self.it_ - self.run_start_it_
        if self.large_regime_ is True or self.large_regime_ is None:
            self.n_evals_large_ += used
        else:
            self.n_evals_small_ += used
        if self.n_evals_large_ > self.n_evals_small_ and self.n_large_restarts_ > 0:
            self.large_regime_ = False
            u = self.rng_.uniform()
            ratio = 0.5 * self.n_samples_large_ / self.n_samples_default_
            popsize = max(2, int(self.n_samples_default_ * ratio ** (self.rng_.uniform() ** 2)))
            return popsize, float(self.variance) * 10.0 ** (-4.0 * u)
        self.large_regime_ = True
        self.n_large_restarts_ += 1
        self.n_samples_large_ = self.n_samples_default_ * 2**self.n_large_restarts_
        return self.n_samples_large_, float(self.variance)


cma_types: dict[str, type[CMAESOptimizer]] = {
    "standard": CMAESOptimizer,
    "restart": RestartCMAESOptimizer,
    "ipop": IPOPCMAESOptimizer,
    "bipop": BIPOPCMAESOptimizer,
}


def fmin(
    objective_function: Callable[[np.ndarray], float],
    cma_type: str = "standard",
    x0=None,
    eval_initial_x: bool = False,
    maxfun: int = 1000,
    maximize: bool = False,
    **kwargs,
) -> tuple[np.ndarray, float]:
    """Minimise (or maximise) a function with CMA-ES.

    Parameters
    ----------
    objective_function : callable
        ``f(x) -> float`` with ``x`` of shape (n_params,).
    cma_type : {'standard', 'restart', 'ipop', 'bipop'}, optional
        Which CMA-ES variant.
    x0 : array-like, shape (n_params,)
        Initial parameters.
    eval_initial_x : bool, optional (default: False)
        Also evaluate ``x0`` and return it if it is the best.
    maxfun : int, optional (default: 1000)
        Maximum number of evaluations (not counting ``x0``). As pycma's ``fmin``
        does, the last one is spent on the mean of the search distribution,
        which is usually closer to the optimum than the best sample. The
        standard variant stops earlier when one of its stop criteria holds.
    maximize : bool, optional (default: False)
        Maximise instead of minimise.
    **kwargs
        Further arguments of the optimizer (``variance``, ``random_state``, ...).

    Returns
    -------
    params : array, shape (n_params,)
        Best parameters.
    fitness : float
        Their function value.
    """
    if cma_type not in cma_types:
        raise ValueError(f"Unknown cma_type {cma_type!r}. Must be one of {sorted(cma_types)}.")
    if x0 is None:
        raise ValueError("fmin needs an initial parameter vector x0")
    x0 = np.array(x0, dtype=float)
    opt = cma_types[cma_type](initial_params=x0, maximize=maximize, **kwargs)
    opt.init(len(x0))
    params = np.empty_like(x0)
    n_evals = 0
    while n_evals < int(maxfun) - 1 and not opt.is_behavior_learning_done():
        opt.get_next_parameters(params)
        opt.set_evaluation_feedback(float(objective_function(params)))
        n_evals += 1
    best_x, best_f = opt.get_best_parameters(), opt.get_best_fitness()
    if int(maxfun) > 0:
        mean = opt.get_best_parameters(method="mean")
        f_mean = float(objective_function(mean))
        if _better(f_mean, best_f, maximize) or n_evals == 0:
            best_x, best_f = mean, f_mean
    if eval_initial_x:
        f0 = float(objective_function(x0))
        if _better(f0, best_f, maximize):
            best_x, best_f = x0.copy(), f0
    return best_x, best_f


def _better(f: float, than: float, maximize: bool) -> bool:
    return f > than if maximize else f < than
