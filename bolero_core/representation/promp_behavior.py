"""Probabilistic movement primitive (ProMP) as a black-box behaviour."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..errors import BoleroError
from ._mp import (
    check_meta_vectors,
    demonstrations,
    import_movement_primitives,
    n_steps_for,
    read_yaml,
    restore_meta_parameters,
    store_meta_parameters,
    write_yaml,
)
from .base import BlackBoxBehavior
from .validation import check_vector

__all__ = ["ProMPBehavior", "PERMITTED_PROMP_METAPARAMETERS", "condition_gaussian"]

PERMITTED_PROMP_METAPARAMETERS = ("x0", "g", "gd", "execution_time")


def condition_gaussian(
    mean: np.ndarray, cov: np.ndarray, A: np.ndarray, y: np.ndarray, noise: float
) -> tuple[np.ndarray, np.ndarray]:
    """Condition ``w ~ N(mean, cov)`` on the observation ``A w = y`` (noise variance ``noise``).

    Parameters
    ----------
    mean : array, shape (n_weights,)
    cov : array, shape (n_weights, n_weights)
    A : array, shape (n_obs, n_weights)
        Linear observation of the weights.
    y : array, shape (n_obs,)
        Observed values.
    noise : float
        Observation noise variance.

    Returns
    -------
    mean, cov : array, shape (n_weights,) and (n_weights, n_weights)
        Posterior of the weights (Paraschos et al. 2013, equations 5 and 6).
    """
    gain = cov @ A.T @ np.linalg.inv(A @ cov @ A.T + noise * np.eye(len(y)))
    mean = mean + gain @ (y - A @ mean)
    cov = cov - gain @ A @ cov
    return mean, 0.5 * (cov + cov.T)


class ProMPBehavior(BlackBoxBehavior):
    """ProMP: a Gaussian distribution over trajectories, executed as its mean.

    Inputs and outputs are positions then velocities (``x x v v`` for two
    task dimensions, as BOLeRo's ProMP); with ``use_covar`` the outputs also
    hold the flattened covariance of ``[positions, velocities]`` at the current
    step. The behaviour runs open loop: step ``k`` gives the (conditioned)
    mean at time ``k * dt``. Meta-parameters ``x0``, ``g`` and ``gd`` condition
    the weight distribution on the start position, the goal position and the
    goal velocity.

    Parameters
    ----------
    execution_time : float, optional (default: 1)
        Duration of the movement in seconds.
    dt : float, optional (default: 0.01)
        Time between two steps in seconds.
    n_features : int, optional (default: 50)
        Radial basis functions per task dimension.
    configuration_file : str or Path, optional
        Model written by :meth:`save`, loaded in :meth:`init`.
    learn_covariance : bool, optional (default: False)
        Make the weight covariance part of the parameters (through its
        Cholesky factor, so every parameter vector gives a valid covariance).
    use_covar : bool, optional (default: False)
        Append the state covariance to the outputs.
    conditioning_variance : float, optional (default: 1e-6)
        Variance of the conditioning observations (m^2 or (m/s)^2).
    n_iter : int, optional (default: 100)
        Maximum iterations of the expectation-maximisation in :meth:`imitate`.

    Attributes
    ----------
    promp_ : movement_primitives.promp.ProMP
        The learnt (unconditioned) weight distribution.
    """

    def __init__(
        self,
        execution_time: float = 1.0,
        dt: float = 0.01,
        n_features: int = 50,
        configuration_file: str | Path | None = None,
        learn_covariance: bool = False,
        use_covar: bool = False,
        conditioning_variance: float = 1e-6,
        n_iter: int = 100,
    ) -> None:
        self.execution_time = float(execution_time)
        self.dt = float(dt)
        self.n_features = int(n_features)
        self.configuration_file = configuration_file
        self.learn_covariance = bool(learn_covariance)
        self.use_covar = bool(use_covar)
        self.conditioning_variance = float(conditioning_variance)
        self.n_iter = int(n_iter)
        self.x0: np.ndarray | None = None
        self.g: np.ndarray | None = None
        self.gd: np.ndarray | None = None
        self.promp_ = None

    # -- construction -----------------------------------------------------------------

    def init(self, n_inputs: int, n_outputs: int) -> None:
        """Build the ProMP for ``n_inputs // 2`` task dimensions."""
        if n_inputs % 2 != 0 or n_inputs == 0:
            raise BoleroError(
                f"a ProMP needs positions and velocities (2 * n_task_dims inputs), got {n_inputs}"
            )
        n = self.n_task_dims = n_inputs // 2
        expected = 2 * n + (4 * n * n if self.use_covar else 0)
        if n_outputs != expected:
            raise BoleroError(
                f"a ProMP of {n} task dimensions (use_covar={self.use_covar}) has {expected} "
                f"outputs, got {n_outputs}"
            )
        model = None
        if self.configuration_file is not None:
            model = read_yaml(self.configuration_file, ("execution_time", "dt", "n_features",
                                                        "weight_mean", "weight_cov"))
            self.execution_time = float(model["execution_time"])
            self.dt = float(model["dt"])
            self.n_features = int(model["n_features"])
        promp = import_movement_primitives("promp")
        self.promp_ = promp.ProMP(n, n_weights_per_dim=self.n_features)
        self.weights_set_ = model is not None  # no made-up movement before weights are given
        if model is not None:
            mean = np.asarray(model["weight_mean"], dtype=float)
            cov = np.asarray(model["weight_cov"], dtype=float)
            if mean.shape != (self.promp_.n_weights,):
                raise BoleroError(
                    f"{self.configuration_file}: expected {self.promp_.n_weights} weights, "
                    f"got {mean.shape}"
                )
            self.promp_.from_weight_distribution(mean, cov)
            restore_meta_parameters(self, model, ("x0", "g", "gd"))
        self._basis_key = None
        self._update()
        self.reset()

    def _times(self) -> np.ndarray:
        return np.linspace(0.0, self.execution_time, n_steps_for(self.execution_time, self.dt))

    def _basis(self) -> tuple[np.ndarray, np.ndarray]:
        """Position and velocity bases, each shape (n_steps, n_task_dims, n_weights).

        Both are linear in the weights, so they are read off the ProMP's public
        interface by evaluating it at unit weight vectors.
        """
        key = (self.execution_time, self.dt)
        if self._basis_key != key:
            mp = import_movement_primitives("promp")
            T = self._times()
            n_w = self.promp_.n_weights
            unit = mp.ProMP(self.n_task_dims, n_weights_per_dim=self.n_features)
            pos, vel = [], []
            for e in np.eye(n_w):
                # ProMP normalises time arrays in place: hand it copies
                pos.append(unit.trajectory_from_weights(T.copy(), e))
                unit.from_weight_distribution(e, np.eye(n_w))
                vel.append(unit.mean_velocities(T.copy()) / self.execution_time)
            self._pos_basis = np.stack(pos, axis=-1)
            self._vel_basis = np.stack(vel, axis=-1)
            self._basis_key = key
        return self._pos_basis, self._vel_basis

    def conditioned_distribution(self) -> tuple[np.ndarray, np.ndarray]:
        """Weight distribution after conditioning on the meta-parameters.

        Returns
        -------
        mean : array, shape (n_weights,)
        cov : array, shape (n_weights, n_weights)
        """
        pos, vel = self._basis()
        mean = np.asarray(self.promp_.weight_mean, dtype=float)
        cov = np.asarray(self.promp_.weight_cov, dtype=float)
        for value, A in ((self.x0, pos[0]), (self.g, pos[-1]), (self.gd, vel[-1])):
            if value is not None:
                mean, cov = condition_gaussian(mean, cov, A, value, self.conditioning_variance)
        return mean, cov

    def _update(self) -> None:
        """Recompute the executed trajectory from the conditioned distribution."""
        check_meta_vectors(self, ("x0", "g", "gd"), self.n_task_dims)
        pos, vel = self._basis()
        mean, cov = self.conditioned_distribution()
        self.Y_ = pos @ mean
        self.Yd_ = vel @ mean
        self.n_steps_ = len(self.Y_)
        if self.use_covar:
            basis = np.concatenate((pos, vel), axis=1)  # (n_steps, 2n, n_weights)
            self.covariances_ = np.einsum("sik,kl,sjl->sij", basis, cov, basis)

    # -- behaviour interface ------------------------------------------------------------

    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        """Set ``x0``, ``g``, ``gd`` (shape (n_task_dims,)) or ``execution_time`` (s)."""
        store_meta_parameters(self, keys, meta_parameters, PERMITTED_PROMP_METAPARAMETERS,
                              "ProMPBehavior")
        if self.promp_ is not None:
            self._update()

    def set_inputs(self, inputs: np.ndarray) -> None:
        """Ignored: the ProMP runs open loop."""

    def get_outputs(self, outputs: np.ndarray) -> None:
        """Mean positions and velocities (and covariance) at the current step."""
        n = self.n_task_dims
        i = min(max(self.step_index_ - 1, 0), self.n_steps_ - 1)
        outputs[:n] = self.Y_[i]
        outputs[n : 2 * n] = self.Yd_[i] if self.step_index_ <= self.n_steps_ else 0.0
        if self.use_covar:
            outputs[2 * n :] = self.covariances_[i].ravel()

    def step(self) -> None:
        """Advance to the next time step.

        Raises
        ------
        BoleroError
            If no weights were given yet (:meth:`set_params`, :meth:`imitate` or a
            model file), as in BOLeRo.
        """
        if not self.weights_set_:
            raise BoleroError("ProMPBehavior: the weights are not set; call set_params or "
                              "imitate first, or load a model (configuration_file)")
        self.step_index_ += 1

    def can_step(self) -> bool:
        return self.step_index_ < self.n_steps_

    def reset(self) -> None:
        self.step_index_ = 0

    # -- parameters ---------------------------------------------------------------------

    def get_n_params(self) -> int:
        """Mean weights, plus the Cholesky factor's lower triangle with ``learn_covariance``."""
        n_w = self.promp_.n_weights
        return n_w + (n_w * (n_w + 1) // 2 if self.learn_covariance else 0)

    def get_params(self) -> np.ndarray:
        mean = np.asarray(self.promp_.weight_mean, dtype=float).copy()
        if not self.learn_covariance:
            return mean
        cov = np.asarray(self.promp_.weight_cov, dtype=float)
        L = np.linalg.cholesky(cov + 1e-12 * np.eye(len(cov)))
        return np.concatenate((mean, L[np.tril_indices(len(cov))]))

    def set_params(self, params: np.ndarray) -> None:
        params = check_vector(params, "params", self.get_n_params())
        n_w = self.promp_.n_weights
        cov = np.asarray(self.promp_.weight_cov, dtype=float)
        if self.learn_covariance:
            L = np.zeros((n_w, n_w))
            L[np.tril_indices(n_w)] = params[n_w:]
            cov = L @ L.T
        self.promp_.from_weight_distribution(params[:n_w].copy(), cov)
        self.weights_set_ = True
        self._update()

    # -- imitation and open loop --------------------------------------------------------

    def imitate(self, X) -> None:
        """Learn the weight distribution from demonstrations (EM, Lazaric & Ghavamzadeh 2010).

        Parameters
        ----------
        X : array, shape (n_task_dims, n_steps, n_demos) or (n_steps, n_task_dims)
            Demonstrated positions (BOLeRo's layout, or one trajectory), each
            sampled uniformly over ``execution_time``.
        """
        Ys = demonstrations(X, self.n_task_dims)
        Ts = np.tile(np.linspace(0.0, self.execution_time, Ys.shape[1]), (len(Ys), 1))
        self.promp_.imitate(Ts.copy(), Ys, n_iter=self.n_iter)
        self.weights_set_ = True
        self._update()

    def trajectory(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Mean positions and velocities, shape (n_steps, n_task_dims), and state covariances.

        Returns
        -------
        Y, Yd : array, shape (n_steps, n_task_dims)
        covariances : array, shape (n_steps, 2 * n_task_dims, 2 * n_task_dims)
            Covariance of ``[positions, velocities]`` at each step.
        """
        pos, vel = self._basis()
        _, cov = self.conditioned_distribution()
        basis = np.concatenate((pos, vel), axis=1)
        covariances = np.einsum("sik,kl,sjl->sij", basis, cov, basis)
        return self.Y_.copy(), self.Yd_.copy(), covariances

    def sample_trajectories(
        self, n_samples: int, random_state: int | np.random.Generator | None = None
    ) -> np.ndarray:
        """Positions of trajectories drawn from the conditioned distribution.

        Returns
        -------
        samples : array, shape (n_samples, n_steps, n_task_dims)
        """
        from .validation import check_random_state

        rng = check_random_state(random_state)
        mean, cov = self.conditioned_distribution()
        weights = rng.multivariate_normal(mean, cov, size=n_samples)
        pos, _ = self._basis()
        return np.einsum("sdk,nk->nsd", pos, weights)

    # -- persistence --------------------------------------------------------------------

    def save(self, filename: str | Path) -> None:
        """Write the weight distribution and meta-parameters to a YAML file."""
        write_yaml(filename, {
            "name": "ProMPBehavior",
            "execution_time": self.execution_time,
            "dt": self.dt,
            "n_features": self.n_features,
            "weight_mean": np.asarray(self.promp_.weight_mean, dtype=float),
            "weight_cov": np.asarray(self.promp_.weight_cov, dtype=float),
            "meta_parameters": {"x0": self.x0, "g": self.g, "gd": self.gd},
        })

    @classmethod
    def load(cls, filename: str | Path, use_covar: bool = False) -> ProMPBehavior:
        """Read a model written by :meth:`save`; the behaviour is initialised."""
        content = read_yaml(filename, ("weight_mean", "n_features"))
        n = len(content["weight_mean"]) // int(content["n_features"])
        behavior = cls(configuration_file=filename, use_covar=use_covar)
        behavior.init(2 * n, 2 * n + (4 * n * n if use_covar else 0))
        return behavior
