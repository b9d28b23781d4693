"""Test-grid evaluation of a run (paper Sec. 4.1): the RMSE over every test point and both effect components, and
how well the model's uncertainty matches its errors, since MUSEL stands on sigma.

Uncertainty quality, from the predictive mean and std per output and the selection's sigma per point:
  nll                   mean Gaussian negative log-likelihood of the true effect per point and output [nats, with
                        effects in metres]: 0.5 log(2 pi s^2) + e^2 / (2 s^2)
  within_1_sigma/2      share of (point, output) errors with |e| <= 1 / 2 predictive std (68.3 % / 95.4 % if the
                        predictive distribution were calibrated and Gaussian)
  sigma_error_spearman  Spearman rank correlation of sigma(x) with the error norm ||e(x)|| over the test points
"""
from __future__ import annotations

import numpy as np

from musel_ros.model.scales import grid_spread
from musel_ros.records import EvaluationRecord
from musel_ros.run.backend import Backend
from musel_ros.task.units import normalised_rmse
from musel_ros.task.test_grid import TestGrid


def average_ranks(values: np.ndarray) -> np.ndarray:
    """Ranks 1..n, ties given the mean of the ranks they span (scipy.stats.rankdata's 'average'): exact half-integers,
    so any correct computation of them is bitwise this one."""
    _, tie_group, tie_counts = np.unique(values, return_inverse=True, return_counts=True)
    ends = np.cumsum(tie_counts)  # the rank of each group's last member
    return (ends - 0.5 * (tie_counts - 1))[tie_group.ravel()].astype(float)


def spearman(a: np.ndarray, b: np.ndarray) -> float:
    """Spearman's rank correlation as scipy.stats.spearmanr computes it, bitwise (tests/test_evaluation.py): the
    correlation coefficient of the average ranks, taken below the diagonal as scipy takes it (np.corrcoef's matrix
    is not symmetric to the last bit). Not scipy.stats itself: its import costs every run process about 0.7 s of
    CPU, for this one number."""
    return float(np.corrcoef(average_ranks(a), average_ranks(b))[1, 0])


def uncertainty_quality(mean: np.ndarray, std: np.ndarray, sigma: np.ndarray, truth: np.ndarray) -> dict[str, float]:
    """mean, std, truth: N x D; sigma: N. The quantities of the module docstring."""
    error = np.asarray(mean, dtype=float) - np.asarray(truth, dtype=float)
    std = np.asarray(std, dtype=float)
    nll = 0.5 * np.log(2 * np.pi * std ** 2) + error ** 2 / (2 * std ** 2)
    norm = np.linalg.norm(error, axis=1)
    ranked = len(error) > 1 and np.ptp(sigma) > 0 and np.ptp(norm) > 0  # a constant ranks nothing
    rank_correlation = spearman(sigma, norm) if ranked else np.nan
    return {"nll": float(np.mean(nll)), "within_1_sigma": float(np.mean(np.abs(error) <= std)),
            "within_2_sigma": float(np.mean(np.abs(error) <= 2 * std)), "sigma_error_spearman": float(rank_correlation)}


def evaluate(backend: Backend, grid: TestGrid, iteration: int, n_train: int) -> EvaluationRecord:
    """The RMSE of the backend's model over the test grid (over all points and effects, per effect, and units-free:
    musel_ros.task.units), with its uncertainty quality."""
    mean, std, sigma = backend.predict(grid.inputs)
    error = mean - grid.effects
    per_output = np.sqrt(np.mean(error ** 2, axis=0))
    return EvaluationRecord(iteration, n_train, len(grid.inputs), float(np.sqrt(np.mean(error ** 2))), per_output,
                            normalised_rmse(per_output, grid_spread(grid.effects)),
                            **uncertainty_quality(mean, std, sigma, grid.effects))
