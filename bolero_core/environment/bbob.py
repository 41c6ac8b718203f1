"""The 24 noiseless BBOB benchmark functions, in maximisation form.

Definitions follow Hansen, Finck, Ros and Auger, "Real-Parameter Black-Box
Optimization Benchmarking 2009: Noiseless Functions Definitions" (INRIA RR-6829).
Each class draws its instance (optimum ``x_opt``, offset ``f_opt``, rotations)
from a seeded :class:`numpy.random.Generator`; ``feedback(x)`` returns
``f_opt - f(x)``, so the maximum ``f_opt`` is reached at ``x_opt`` and the
regret of ``x`` is ``feedback(x) - f_opt <= 0``. The search domain is
``[-5, 5]^D``; several functions add BBOB's boundary penalty outside it.
"""

from __future__ import annotations

import numpy as np

from ..optimizer.validation import check_random_state

__all__ = [
    "BBOBFunction", "FUNCTIONS", "SEPARABLE_FUNCTIONS", "MODERATE_FUNCTIONS",
    "ILL_CONDITIONED_FUNCTIONS", "MULTIMODAL_STRUCTURED_FUNCTIONS",
    "MULTIMODAL_WEAKLY_STRUCTURED_FUNCTIONS", "UNIMODAL_FUNCTIONS",
    "t_osc", "t_asy", "lambda_diag", "f_pen", "generate_rotation",
    "Sphere", "Ellipsoidal", "Rastrigin", "BuecheRastrigin", "LinearSlope",
    "AttractiveSector", "StepEllipsoidal", "Rosenbrock", "RosenbrockRotated",
    "EllipsoidalRotated", "Discus", "BentCigar", "SharpRidge", "DifferentPowers",
    "RastriginRotated", "Weierstrass", "SchaffersF7", "SchaffersF7Ill",
    "CompositeGriewankRosenbrockF8F2", "Schwefel", "GallaghersGaussian101mePeaks",
    "GallaghersGaussian21hiPeaks", "Katsuura", "LunacekBiRastrigin",
]


# -- transformations of BBOB ----------------------------------------------------
def t_osc(x):
    """Oscillation transformation T_osc (smooth, coordinate-wise, keeps the sign)."""
    x = np.asarray(x, dtype=float)
    x_hat = np.log(np.abs(x), out=np.zeros_like(x), where=x != 0)
    c1 = np.where(x > 0, 10.0, 5.5)
    c2 = np.where(x > 0, 7.9, 3.1)
    return np.sign(x) * np.exp(x_hat + 0.049 * (np.sin(c1 * x_hat) + np.sin(c2 * x_hat)))


def t_asy(x, beta: float) -> np.ndarray:
    """Asymmetry transformation T_asy^beta, shape (n_dims,)."""
    x = np.asarray(x, dtype=float)
    t = np.linspace(0.0, 1.0, len(x)) if len(x) > 1 else np.zeros(1)
    positive = x > 0
    out = x.copy()
    out[positive] = x[positive] ** (1.0 + beta * t[positive] * np.sqrt(x[positive]))
    return out


def lambda_diag(n_dims: int, alpha: float) -> np.ndarray:
    """Diagonal of Lambda^alpha: ``alpha ** (0.5 * (i - 1) / (D - 1))``, shape (n_dims,)."""
    return alpha ** (0.5 * _ramp(n_dims))


def f_pen(x) -> float:
    """Boundary penalty ``sum(max(0, |x_i| - 5)^2)``."""
    return float(np.sum(np.maximum(0.0, np.abs(x) - 5.0) ** 2))


def generate_rotation(rng: np.random.Generator, n_dims: int) -> np.ndarray:
    """A random orthogonal matrix (Gram-Schmidt of a Gaussian matrix), shape (n_dims, n_dims)."""
    q, r = np.linalg.qr(rng.standard_normal((n_dims, n_dims)))
    return q * np.sign(np.diag(r))


def _ramp(n_dims: int) -> np.ndarray:
    """``(i - 1) / (D - 1)`` for i = 1..D (zero for D = 1)."""
    return np.linspace(0.0, 1.0, n_dims) if n_dims > 1 else np.zeros(1)


def _rastrigin(z: np.ndarray) -> float:
    return float(10.0 * (len(z) - np.sum(np.cos(2.0 * np.pi * z))) + z @ z)


def _rosenbrock(z: np.ndarray) -> np.ndarray:
    return 100.0 * (z[:-1] ** 2 - z[1:]) ** 2 + (z[:-1] - 1.0) ** 2


def _conditioned(outer: np.ndarray, alpha: float, inner: np.ndarray) -> np.ndarray:
    """``outer @ Lambda^alpha @ inner`` of two rotations, shape (n_dims, n_dims)."""
    return outer @ (lambda_diag(len(inner), alpha)[:, None] * inner)


# -- base class -------------------------------------------------------------------
class BBOBFunction:
    """Base of the BBOB functions (maximisation form).

    Parameters
    ----------
    random_state : int, numpy.random.Generator or None
        Seed or generator of the instance.
    n_dims : int
        Number of dimensions D.

    Attributes
    ----------
    x_opt : array, shape (n_dims,)
        Location of the maximum.
    f_opt : float
        The maximum: ``feedback(x_opt) == f_opt``.
    """

    def __init__(self, random_state, n_dims: int) -> None:
        n_dims = int(n_dims)
        if n_dims <= 0:
            raise ValueError(f"n_dims must be positive, got {n_dims}")
        self.rng = check_random_state(random_state)
        self.n_dims = n_dims
        self.x_opt = np.round(self.rng.uniform(-4.0, 4.0, n_dims), 4)
        self.x_opt[self.x_opt == 0] = -1e-5
        r = self.rng.standard_normal(2)
        self.f_opt = float(np.clip(np.round(100.0 * r[0] / r[1], 2), -1000.0, 1000.0))

    def _raw(self, x: np.ndarray) -> float:
        """BBOB's f(x) - f_opt (minimised, zero at the optimum)."""
        raise NotImplementedError

    def feedback(self, x, x_opt_offset=None) -> float:
        """Reward of ``x``, shape (n_dims,): ``f_opt - f(x)``.

        ``x_opt_offset`` (shape (n_dims,)) moves the whole landscape, so the
        maximum is at ``x_opt + x_opt_offset`` (used by the contextual functions).
        """
        x = np.asarray(x, dtype=float)
        if x.shape != (self.n_dims,):
            raise ValueError(f"expected x of shape ({self.n_dims},), got {x.shape}")
        if x_opt_offset is not None:
            x = x - np.asarray(x_opt_offset, dtype=float)
        return self.f_opt - float(self._raw(x))

    def _draw_rotations(self) -> None:
        """Draw the rotations ``R`` and then ``Q`` from the instance's generator."""
        self.R = generate_rotation(self.rng, self.n_dims)
        self.Q = generate_rotation(self.rng, self.n_dims)

    def _rotated_rosenbrock(self) -> None:
        """Scale, rotation and optimum of f9 and f19: ``x_opt = R^T (0.5 / scale)``."""
        self.scale = max(1.0, np.sqrt(self.n_dims) / 8.0)
        self.R = generate_rotation(self.rng, self.n_dims)
        self.x_opt = self.R.T @ np.full(self.n_dims, 0.5 / self.scale)

    def __call__(self, x) -> float:
        return self.feedback(x)


# -- separable functions -------------------------------------------------------------
class Sphere(BBOBFunction):
    """f1, sphere: unimodal, rotation invariant; measures the optimal convergence rate."""

    def _raw(self, x):
        d = x - self.x_opt
        return d @ d


class Ellipsoidal(BBOBFunction):
    """f2, separable ellipsoid with monotone transformation, condition 1e6."""

    def __init__(self, random_state, n_dims, condition: float = 1e6):
        super().__init__(random_state, n_dims)
        self.scales = condition ** _ramp(n_dims)

    def _raw(self, x):
        return self.scales @ t_osc(x - self.x_opt) ** 2


class Rastrigin(BBOBFunction):
    """f3, separable Rastrigin with T_osc and T_asy: about 10^D local optima."""

    def __init__(self, random_state, n_dims, condition: float = 10.0):
        super().__init__(random_state, n_dims)
        self.scales = lambda_diag(n_dims, condition)

    def _raw(self, x):
        return _rastrigin(self.scales * t_asy(t_osc(x - self.x_opt), 0.2))


class BuecheRastrigin(BBOBFunction):
    """f4, skewed Rastrigin-Bueche: like f3 with asymmetric odd coordinates."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self.x_opt[::2] = np.abs(self.x_opt[::2])
        self.scales = lambda_diag(n_dims, 10.0)

    def _raw(self, x):
        z = t_osc(x - self.x_opt)
        s = self.scales.copy()
        odd = np.zeros(self.n_dims, dtype=bool)
        odd[::2] = True  # BBOB's odd indices i = 1, 3, ... are 0, 2, ... here
        s[odd & (z > 0)] *= 10.0
        return _rastrigin(s * z) + 100.0 * f_pen(x)


class LinearSlope(BBOBFunction):
    """f5, linear slope: the optimum is at the border of the domain, x_opt = 5 * (+-1)."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self.x_opt = 5.0 * np.sign(self.x_opt)
        self.slopes = np.sign(self.x_opt) * 10.0 ** _ramp(n_dims)

    def _raw(self, x):
        z = np.where(self.x_opt * x < 25.0, x, self.x_opt)
        return np.sum(5.0 * np.abs(self.slopes) - self.slopes * z)


# -- moderate conditioning ------------------------------------------------------------
class AttractiveSector(BBOBFunction):
    """f6, attractive sector: highly asymmetric, only one hyper-orthant is attractive."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._draw_rotations()
        self.M = _conditioned(self.Q, 10.0, self.R)

    def _raw(self, x):
        z = self.M @ (x - self.x_opt)
        s = np.where(z * self.x_opt > 0, 100.0, 1.0)
        return t_osc(np.sum((s * z) ** 2)) ** 0.9


class StepEllipsoidal(BBOBFunction):
    """f7, step ellipsoid: plateaus of zero gradient, condition 100."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._draw_rotations()
        self.M = lambda_diag(n_dims, 10.0)[:, None] * self.R
        self.scales = 100.0 ** _ramp(n_dims)

    def _raw(self, x):
        z_hat = self.M @ (x - self.x_opt)
        z_tilde = np.where(np.abs(z_hat) > 0.5, np.floor(0.5 + z_hat),
                           np.floor(0.5 + 10.0 * z_hat) / 10.0)
        z = self.Q @ z_tilde
        return 0.1 * max(abs(z_hat[0]) / 1e4, self.scales @ z**2) + f_pen(x)


class Rosenbrock(BBOBFunction):
    """f8, Rosenbrock (original): a long curved valley; x_opt lies in [-3, 3]^D."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self.x_opt *= 0.75
        self.scale = max(1.0, np.sqrt(n_dims) / 8.0)

    def _raw(self, x):
        return np.sum(_rosenbrock(self.scale * (x - self.x_opt) + 1.0))


class RosenbrockRotated(BBOBFunction):
    """f9, rotated Rosenbrock."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._rotated_rosenbrock()

    def _raw(self, x):
        return np.sum(_rosenbrock(self.scale * (self.R @ x) + 0.5))


# -- high conditioning -----------------------------------------------------------------
class EllipsoidalRotated(BBOBFunction):
    """f10, rotated ellipsoid, condition 1e6."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self.R = generate_rotation(self.rng, n_dims)
        self.scales = 1e6 ** _ramp(n_dims)

    def _raw(self, x):
        return self.scales @ t_osc(self.R @ (x - self.x_opt)) ** 2


class Discus(BBOBFunction):
    """f11, discus: one sensitive direction, condition 1e6."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self.R = generate_rotation(self.rng, n_dims)

    def _raw(self, x):
        z = t_osc(self.R @ (x - self.x_opt))
        return 1e6 * z[0] ** 2 + np.sum(z[1:] ** 2)


class BentCigar(BBOBFunction):
    """f12, bent cigar: a smooth but narrow ridge, condition 1e6."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self.R = generate_rotation(self.rng, n_dims)

    def _raw(self, x):
        z = self.R @ t_asy(self.R @ (x - self.x_opt), 0.5)
        return z[0] ** 2 + 1e6 * np.sum(z[1:] ** 2)


class SharpRidge(BBOBFunction):
    """f13, sharp ridge: a non-differentiable ridge."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._draw_rotations()
        self.M = _conditioned(self.Q, 10.0, self.R)

    def _raw(self, x):
        z = self.M @ (x - self.x_opt)
        return z[0] ** 2 + 100.0 * np.sqrt(np.sum(z[1:] ** 2))


class DifferentPowers(BBOBFunction):
    """f14, different powers: sensitivities that differ per coordinate."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self.R = generate_rotation(self.rng, n_dims)
        self.powers = 2.0 + 4.0 * _ramp(n_dims)

    def _raw(self, x):
        return np.sqrt(np.sum(np.abs(self.R @ (x - self.x_opt)) ** self.powers))


# -- multi-modal, adequate global structure -----------------------------------------------
class RastriginRotated(BBOBFunction):
    """f15, rotated Rastrigin: about 10^D local optima, non-separable."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._draw_rotations()
        self.M = _conditioned(self.R, 10.0, self.Q)

    def _raw(self, x):
        return _rastrigin(self.M @ t_asy(t_osc(self.R @ (x - self.x_opt)), 0.2))


class Weierstrass(BBOBFunction):
    """f16, Weierstrass: highly rugged and repetitive, non-unique optimum."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._draw_rotations()
        self.M = _conditioned(self.R, 0.01, self.Q)
        k = np.arange(12)
        self.amplitudes = 0.5**k
        self.frequencies = 3.0**k
        self.f0 = float(np.sum(self.amplitudes * np.cos(np.pi * self.frequencies)))

    def _raw(self, x):
        z = self.M @ t_osc(self.R @ (x - self.x_opt))
        terms = self.amplitudes * np.cos(2.0 * np.pi * np.outer(z + 0.5, self.frequencies))
        return 10.0 * (np.sum(terms) / self.n_dims - self.f0) ** 3 + 10.0 / self.n_dims * f_pen(x)


class SchaffersF7(BBOBFunction):
    """f17, Schaffers F7 (condition 10): asymmetric, frequency and amplitude modulated."""

    condition = 10.0

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._draw_rotations()
        self.M = lambda_diag(n_dims, self.condition)[:, None] * self.Q

    def _raw(self, x):
        z = self.M @ t_asy(self.R @ (x - self.x_opt), 0.5)
        if self.n_dims < 2:
            return 10.0 * f_pen(x)
        s = np.sqrt(z[:-1] ** 2 + z[1:] ** 2)
        return np.mean(np.sqrt(s) * (1.0 + np.sin(50.0 * s**0.2) ** 2)) ** 2 + 10.0 * f_pen(x)


class SchaffersF7Ill(SchaffersF7):
    """f18, Schaffers F7 with condition 1000."""

    condition = 1000.0


class CompositeGriewankRosenbrockF8F2(BBOBFunction):
    """f19, composite Griewank-Rosenbrock F8F2: Rosenbrock's valley made rugged."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._rotated_rosenbrock()

    def _raw(self, x):
        if self.n_dims < 2:
            return 0.0
        s = _rosenbrock(self.scale * (self.R @ x) + 0.5)
        return 10.0 * np.mean(s / 4000.0 - np.cos(s)) + 10.0


# -- multi-modal, weak global structure ------------------------------------------------------
class Schwefel(BBOBFunction):
    """f20, Schwefel x sin(x): 2^D prominent minima near the corners of the domain."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self.signs = np.where(self.rng.uniform(size=n_dims) < 0.5, -1.0, 1.0)
        self.x_opt = 0.5 * 4.2096874633 * self.signs
        self.scales = lambda_diag(n_dims, 10.0)

    def _raw(self, x):
        x_hat = 2.0 * self.signs * x
        two_opt = 2.0 * np.abs(self.x_opt)
        z_hat = x_hat.copy()
        z_hat[1:] += 0.25 * (x_hat[:-1] - two_opt[:-1])
        z = 100.0 * (self.scales * (z_hat - two_opt) + two_opt)
        return (-np.mean(z * np.sin(np.sqrt(np.abs(z)))) / 100.0 + 4.189828872724339
                + 100.0 * f_pen(z / 100.0))


class GallaghersGaussian101mePeaks(BBOBFunction):
    """f21, Gallagher's Gaussian 101 peaks: 101 optima of random position and height."""

    n_peaks = 101
    alpha_max = 1000.0      # the alphas of the local peaks are alpha_max ** (2 j / (n - 2))
    alpha_global = 1000.0
    domain = 5.0            # local peaks in [-domain, domain]^D, the global one in 0.8 of it

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        n = self.n_peaks
        self.R = generate_rotation(self.rng, n_dims)
        self.w = np.hstack([10.0, 1.1 + 8.0 * np.arange(n - 1) / (n - 2)])
        alphas = self.alpha_max ** (2.0 * np.arange(n - 1) / (n - 2))
        alphas = np.hstack([self.alpha_global, self.rng.permutation(alphas)])
        # C_i = Lambda^alpha_i / alpha_i^(1/4), diagonal permuted per peak
        self.C = np.array([self.rng.permutation(lambda_diag(n_dims, a)) / a**0.25
                           for a in alphas])
        self.Y = self.rng.uniform(-self.domain, self.domain, (n, n_dims))
        self.Y[0] *= 0.8
        self.x_opt = self.Y[0].copy()

    def _raw(self, x):
        d = (x - self.Y) @ self.R.T           # rows R (x - y_i)
        exponents = -0.5 / self.n_dims * np.sum(self.C * d**2, axis=1)
        return float(t_osc(10.0 - np.max(self.w * np.exp(exponents))) ** 2 + f_pen(x))


class GallaghersGaussian21hiPeaks(GallaghersGaussian101mePeaks):
    """f22, Gallagher's Gaussian 21 peaks: like f21 with conditioning up to 1000."""

    n_peaks = 21
    alpha_global = 1000.0**2
    domain = 4.9


class Katsuura(BBOBFunction):
    """f23, Katsuura: highly rugged, more than 10^D global optima."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._draw_rotations()
        self.M = _conditioned(self.Q, 100.0, self.R)
        self.powers_of_two = 2.0 ** np.arange(1, 33)

    def _raw(self, x):
        z = self.M @ (x - self.x_opt)
        scaled = np.outer(z, self.powers_of_two)
        sums = np.sum(np.abs(scaled - np.round(scaled)) / self.powers_of_two, axis=1)
        d = self.n_dims
        factors = (1.0 + np.arange(1, d + 1) * sums) ** (10.0 / d**1.2)
        return 10.0 / d**2 * np.prod(factors) - 10.0 / d**2 + f_pen(x)


class LunacekBiRastrigin(BBOBFunction):
    """f24, Lunacek bi-Rastrigin: two funnels, deceptive for large populations."""

    def __init__(self, random_state, n_dims):
        super().__init__(random_state, n_dims)
        self._draw_rotations()
        self.M = _conditioned(self.Q, 100.0, self.R)
        self.mu0 = 2.5
        self.s = 1.0 - 1.0 / (2.0 * np.sqrt(n_dims + 20.0) - 8.2)
        self.mu1 = -np.sqrt((self.mu0**2 - 1.0) / self.s)
        self.signs = np.where(self.rng.uniform(size=n_dims) < 0.5, -1.0, 1.0)
        self.x_opt = 0.5 * self.mu0 * self.signs

    def _raw(self, x):
        x_hat = 2.0 * self.signs * x
        z = self.M @ (x_hat - self.mu0)
        funnels = min(np.sum((x_hat - self.mu0) ** 2),
                      self.n_dims + self.s * np.sum((x_hat - self.mu1) ** 2))
        return (funnels + 10.0 * (self.n_dims - np.sum(np.cos(2.0 * np.pi * z)))
                + 1e4 * f_pen(x))


FUNCTIONS: dict[str, type[BBOBFunction]] = {
    "Sphere": Sphere,
    "Ellipsoidal": Ellipsoidal,
    "Rastrigin": Rastrigin,
    "BuecheRastrigin": BuecheRastrigin,
    "LinearSlope": LinearSlope,
    "AttractiveSector": AttractiveSector,
    "StepEllipsoidal": StepEllipsoidal,
    "Rosenbrock": Rosenbrock,
    "RosenbrockRotated": RosenbrockRotated,
    "EllipsoidalRotated": EllipsoidalRotated,
    "Discus": Discus,
    "BentCigar": BentCigar,
    "SharpRidge": SharpRidge,
    "DifferentPowers": DifferentPowers,
    "RastriginRotated": RastriginRotated,
    "Weierstrass": Weierstrass,
    "SchaffersF7": SchaffersF7,
    "SchaffersF7Ill": SchaffersF7Ill,
    "CompositeGriewankRosenbrockF8F2": CompositeGriewankRosenbrockF8F2,
    "Schwefel": Schwefel,
    "GallaghersGaussian101mePeaks": GallaghersGaussian101mePeaks,
    "GallaghersGaussian21hiPeaks": GallaghersGaussian21hiPeaks,
    "Katsuura": Katsuura,
    "LunacekBiRastrigin": LunacekBiRastrigin,
}
"""Function name -> class, in BBOB order (f1 ... f24)."""

SEPARABLE_FUNCTIONS = ["Sphere", "Ellipsoidal", "Rastrigin", "BuecheRastrigin", "LinearSlope"]
MODERATE_FUNCTIONS = ["AttractiveSector", "StepEllipsoidal", "Rosenbrock", "RosenbrockRotated"]
ILL_CONDITIONED_FUNCTIONS = ["EllipsoidalRotated", "Discus", "BentCigar", "SharpRidge",
                             "DifferentPowers"]
MULTIMODAL_STRUCTURED_FUNCTIONS = ["RastriginRotated", "Weierstrass", "SchaffersF7",
                                   "SchaffersF7Ill", "CompositeGriewankRosenbrockF8F2"]
MULTIMODAL_WEAKLY_STRUCTURED_FUNCTIONS = ["Schwefel", "GallaghersGaussian101mePeaks",
                                          "GallaghersGaussian21hiPeaks", "Katsuura",
                                          "LunacekBiRastrigin"]
UNIMODAL_FUNCTIONS = SEPARABLE_FUNCTIONS[:2] + ["LinearSlope"] + MODERATE_FUNCTIONS \
    + ILL_CONDITIONED_FUNCTIONS
