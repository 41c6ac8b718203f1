"""Weighted Gaussian fits shared by REPS-style optimizers."""

from __future__ import annotations

import numpy as np

__all__ = ["weighted_mean_and_covariance", "gaussian_samples"]


def weighted_mean_and_covariance(samples: np.ndarray, weights: np.ndarray
                                 ) -> tuple[np.ndarray, np.ndarray]:
    """Weighted maximum-likelihood mean and unbiased weighted covariance.

    Parameters
    ----------
    samples : array, shape (n_samples, n_params)
        Samples.
    weights : array, shape (n_samples,)
        Non-negative weights (normalised here).

    Returns
    -------
    mean : array, shape (n_params,)
    cov : array, shape (n_params, n_params)
    """
    w = np.asarray(weights, dtype=float)
    w = np.maximum(w, np.finfo(float).tiny)
    w = w / w.sum()
    mean = w @ samples
    residuals = samples - mean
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
