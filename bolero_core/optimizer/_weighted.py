"""Weighted Gaussian fits shared by REPS-style optimizers."""

from __future__ import annotations

import numpy as np

__all__ = ["weighted_mean_and_covariance", "gaussian_samples", "gaussian_kl"]


def weighted_mean_and_covariance(samples: np.ndarray, weights: np.ndarray,
                                 center: np.ndarray | None = None
                                 ) -> tuple[np.ndarray, np.ndarray]:
    """Weighted maximum-likelihood mean and unbiased weighted covariance.

    Parameters
    ----------
    samples : array, shape (n_samples, n_params)
        Samples.
    weights : array, shape (n_samples,)
        Non-negative weights (normalised here).
    center : array, shape (n_params,), optional
        Take the covariance about this point (the mean of the distribution that
        drew the samples) instead of about the new mean: it then also holds the
        step of the mean, so the search widens in the direction it moves (as
        CMA-ES's rank-mu update and BOLeRo's C-REPS do).

    Returns
    -------
    mean : array, shape (n_params,)
    cov : array, shape (n_params, n_params)
    """
    w = np.asarray(weights, dtype=float)
    w = np.maximum(w, np.finfo(float).tiny)
    w = w / w.sum()
    mean = w @ samples
    residuals = samples - (mean if center is None else center)
    # unbiased for reliability weights: divide by 1 - sum(w^2) instead of 1
    norm = max(1.0 - np.sum(w**2), 1e-12)
    cov = (w[:, None] * residuals).T @ residuals / norm
    return mean, 0.5 * (cov + cov.T)


def gaussian_samples(rng: np.random.Generator, mean: np.ndarray, cov: np.ndarray,
                     n_samples: int) -> np.ndarray:
    """Samples of N(mean, cov), shape (n_samples, n_params); ``cov`` may be singular."""
    eigvals, eigvecs = np.linalg.eigh(0.5 * (cov + cov.T))
    root = eigvecs * np.sqrt(np.maximum(eigvals, 0.0))
    return mean + rng.standard_normal((n_samples, len(mean))) @ root.T


def gaussian_kl(mean: np.ndarray, cov: np.ndarray, old_mean: np.ndarray,
                old_cov: np.ndarray) -> float:
    """KL(N(mean, cov) || N(old_mean, old_cov)) in nats; ``old_cov`` must be regular."""
    inv_old = np.linalg.inv(old_cov)
    d = mean - old_mean
    _, logdet = np.linalg.slogdet(cov)
    _, logdet_old = np.linalg.slogdet(old_cov)
    return 0.5 * float(np.trace(inv_old @ cov) + d @ inv_old @ d - len(mean)
                       + logdet_old - logdet)
