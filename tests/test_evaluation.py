"""Uncertainty quality of an evaluation (musel_ros.run.evaluation) against statistical facts and hand-worked values."""
import math

import numpy as np
import pytest
from scipy import stats

from musel_ros.run.evaluation import average_ranks, spearman, uncertainty_quality


def test_a_calibrated_gaussian_model_gets_the_textbook_values():
    rng = np.random.default_rng(0)
    std = np.full((200_000, 2), [0.01, 0.03])
    truth = rng.standard_normal(std.shape) * std  # errors drawn from the predictive distribution, mean 0
    quality = uncertainty_quality(np.zeros_like(truth), std, np.sqrt((std ** 2).sum(1)), truth)
    assert quality["within_1_sigma"] == pytest.approx(0.6827, abs=0.004)  # erf(1 / sqrt 2)
    assert quality["within_2_sigma"] == pytest.approx(0.9545, abs=0.002)  # erf(2 / sqrt 2)
    expected_nll = np.mean(0.5 * np.log(2 * math.pi * np.array([0.01, 0.03]) ** 2) + 0.5)  # E[e^2 / 2 s^2] = 1/2
    assert quality["nll"] == pytest.approx(expected_nll, abs=0.01)


def test_hand_worked_example():
    truth = np.array([[0.1, 0.0], [0.3, 0.0], [0.0, 0.25]])  # error norms 0.1, 0.3, 0.25: ranks 1, 3, 2
    std = np.full((3, 2), 0.1)
    quality = uncertainty_quality(np.zeros_like(truth), std, np.array([1.0, 2.0, 3.0]), truth)
    assert quality["within_1_sigma"] == pytest.approx(4 / 6)   # 0.3 and 0.25 exceed 0.1 (0.1 itself counts)
    assert quality["within_2_sigma"] == pytest.approx(4 / 6)   # and 0.2
    assert quality["sigma_error_spearman"] == pytest.approx(0.5)  # 1 - 6 (0 + 1 + 1) / (3 (9 - 1))


def test_overconfident_model_is_flagged():
    truth = np.full((100, 2), 0.05)
    quality = uncertainty_quality(np.zeros_like(truth), np.full_like(truth, 0.01), np.ones(100), truth)
    assert quality["within_2_sigma"] == 0.0
    assert quality["nll"] == pytest.approx(8.8137, abs=1e-3)  # 5 std off: 25 / 2 + 0.5 ln(2 pi 1e-4) = 12.5 - 3.6863
    assert math.isnan(quality["sigma_error_spearman"])  # a constant sigma ranks nothing


@pytest.mark.parametrize("n, levels", [(2, None), (7, 3), (500, None), (500, 40), (2000, 5)])
def test_spearman_is_scipys_bitwise_with_and_without_ties(n, levels):
    """The reference library: scipy.stats' average ranks and Spearman's rho, to the last bit (levels: values drawn
    from that many distinct ones, so that ties abound)."""
    rng = np.random.default_rng(n)
    a, b = rng.standard_normal(n), rng.lognormal(size=n)
    if levels:
        a, b = rng.integers(levels, size=n).astype(float), np.round(b, 1)
    for x in (a, b):
        assert average_ranks(x).tobytes() == stats.rankdata(x).tobytes()
    assert np.float64(spearman(a, b)).tobytes() == np.float64(stats.spearmanr(a, b).statistic).tobytes()
