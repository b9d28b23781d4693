"""IVR and EPIG: the selectors that target the error of the predictions at the task's inputs directly, from the
learner's joint Gaussian posterior over [candidates; reference inputs].

Reference inputs x* are drawn from the task's input distribution (the candidates' sampler, TaskSpace.sample), fresh
for every selection with the request's seed (SelectorConfig.reference_inputs of them). For each effect output e the
learner gives the latent posterior covariance S_e over the C candidates and the R reference inputs and its noise
variance s_e^2 (EffectLearner.joint_covariance, effect units), and the outputs are independent given the model:

- ivr, integrated posterior variance reduction (ALC / IMSE, Cohn 1996; BoTorch's qNegIntegratedPosteriorVariance):
  how much the variance of f at the reference inputs drops once y(x) is observed,
      IVR(x) = (1/R) sum_r sum_e S_e(x*_r, x)^2 / (S_e(x, x) + s_e^2),
  the reduction of the mean of the summed variances sigma_f^2 = sum_e var f_e, the quantity the paper's sigma
  (Eq. 3) is the square root of. tests/test_prediction_oriented.py checks its ranking against BoTorch's.
- epig, expected predictive information gain (Bickford Smith, Kirsch, Farquhar, Gal, Foster & Rainforth 2023,
  "Prediction-oriented Bayesian active learning", AISTATS): "the expected information gain in predictive space",
  EPIG(x) = E_{x* ~ p*} I(y; y* | x, x*). For jointly Gaussian y = f(x) + noise and y* = f(x*) + noise the mutual
  information has a closed form, and independent outputs add:
      EPIG(x) = (1/R) sum_r sum_e -1/2 log(1 - rho_e^2),
      rho_e^2 = S_e(x, x*_r)^2 / ((S_e(x, x) + s_e^2) (S_e(x*_r, x*_r) + s_e^2)),
  checked against the paper's Monte Carlo estimator (samples of f) in the suite.
- BALD for regression with a Gaussian likelihood is I(y; f | x) = 1/2 sum_e log(1 + var f_e(x) / s_e^2): with one
  output it ranks exactly like sigma (both grow with var f alone); with several it ranks by prod_e (1 + var f_e /
  s_e^2) where sigma ranks by sum_e var f_e, close but not equal. The `sigma` strategy stands for it.

Batches (k > 1) are greedy: after a pick, the covariance is conditioned on an observation there (its label is not
needed: a Gaussian posterior's covariance does not depend on it), S <- S - S(:, x) S(x, :) / (S(x, x) + s^2)
(Conditioning), and the next pick maximises the score under that posterior. A pick's utility is its score when picked; ties are broken at
random like every strategy's.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from musel_ros.selection.utility import Selection, peer_selection


class Blocks(NamedTuple):
    """What the scores read of a joint posterior: the candidates' noisy variances (E x C), the candidate-reference
    covariances (E x C x R) and the reference inputs' noisy variances (E x R)."""

    candidate: np.ndarray
    cross: np.ndarray
    reference: np.ndarray


def blocks(covariance: np.ndarray, noise: np.ndarray, n_candidates: int) -> Blocks:
    """The Blocks of an E x M x M latent covariance over [C candidates; M - C reference inputs], noise variances E."""
    diagonal = np.diagonal(covariance, axis1=1, axis2=2) + noise[:, None]
    return Blocks(diagonal[:, :n_candidates], covariance[:, :n_candidates, n_candidates:].copy(),
                  diagonal[:, n_candidates:].copy())


def _ivr(b: Blocks) -> np.ndarray:
    return (np.square(b.cross).mean(axis=2) / b.candidate).sum(axis=0)


def _epig(b: Blocks) -> np.ndarray:
    correlation = np.square(b.cross) / (b.candidate[:, :, None] * b.reference[:, None, :])
    return (-0.5 * np.log1p(-correlation)).mean(axis=2).sum(axis=0)


SCORES = {"ivr": _ivr, "epig": _epig}  # one per musel_ros.selection.strategies.PREDICTION_ORIENTED


def ivr_scores(covariance: np.ndarray, noise: np.ndarray, n_candidates: int) -> np.ndarray:
    """IVR of every candidate (C,): the mean drop of sum_e var f_e over the reference inputs (module docstring).
    covariance: E x M x M latent, the C candidates first, then the R = M - C reference inputs; noise: E variances."""
    return _ivr(blocks(covariance, noise, n_candidates))


def epig_scores(covariance: np.ndarray, noise: np.ndarray, n_candidates: int) -> np.ndarray:
    """EPIG of every candidate (C,) in nats, the Gaussian closed form (module docstring); arguments as ivr_scores."""
    return _epig(blocks(covariance, noise, n_candidates))


class Conditioning:
    """The Blocks of a joint posterior conditioned on observations at chosen rows, one rank-1 update per row and
    output, without updating the whole M x M matrix: the conditioned column of row p is S(:, p) - sum_j v_j v_j(p)
    over the earlier rows' vectors v_j = (conditioned column of p_j) / sqrt(its noisy variance) (an incremental
    pivoted Cholesky), O(k M) per row instead of O(M^2)."""

    def __init__(self, covariance: np.ndarray, noise: np.ndarray, n_candidates: int):
        self.covariance, self.noise, self.n_candidates = covariance, noise, n_candidates
        self.blocks = blocks(covariance, noise, n_candidates)
        self.vectors: list[np.ndarray] = []  # E x M each

    def observe(self, row: int) -> None:
        """Condition on an observation (its label is not needed) at `row` of the joint inputs."""
        column = self.covariance[:, :, row].copy()
        for v in self.vectors:
            column -= v * v[:, row:row + 1]
        v = column / np.sqrt(column[:, row] + self.noise)[:, None]
        self.vectors.append(v)
        c = self.n_candidates
        b = self.blocks
        b.candidate[...] -= np.square(v[:, :c])
        b.reference[...] -= np.square(v[:, c:])
        b.cross[...] -= v[:, :c, None] * v[:, None, c:]


def prediction_oriented(strategy: str, k: int, covariance: np.ndarray, noise: np.ndarray, n_candidates: int,
                        rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The k greedy picks of IVR or EPIG, their scores when picked, and every candidate's score before any pick.

    covariance: E x M x M latent joint posterior covariance over [C candidates; M - C reference inputs], noise: E
    noise variances (both in the same units)."""
    if not 1 <= k <= n_candidates:
        raise ValueError(f"k must be in [1, {n_candidates}] for {n_candidates} candidates, got {k}")
    covariance, noise = np.asarray(covariance, dtype=float), np.asarray(noise, dtype=float)
    if covariance.ndim != 3 or covariance.shape[1] != covariance.shape[2] or len(noise) != len(covariance):
        raise ValueError(f"covariance must be E x M x M with E noise variances, got {covariance.shape} and "
                         f"{noise.shape}")
    if covariance.shape[1] <= n_candidates:
        raise ValueError(f"{strategy} needs reference inputs after the {n_candidates} candidates, got "
                         f"{covariance.shape[1]} rows in all")
    score_of, posterior = SCORES[strategy], Conditioning(covariance, noise, n_candidates)
    initial = score_of(posterior.blocks)
    score, tie_order = initial, rng.permutation(n_candidates)
    available = np.ones(n_candidates, dtype=bool)
    picks, pick_scores = [], []
    for step in range(k):
        if step:
            posterior.observe(picks[-1])
            score = score_of(posterior.blocks)
        order = tie_order[available[tie_order]]
        pick = int(order[np.argmax(score[order])])
        picks.append(pick)
        pick_scores.append(score[pick])
        available[pick] = False
    return np.array(picks), np.array(pick_scores), initial


def select_by_prediction(strategy: str, k: int, candidates_encoded: np.ndarray, train_encoded: np.ndarray,
                         sigma: np.ndarray, lp: np.ndarray, covariance: np.ndarray, noise: np.ndarray,
                         rng: np.random.Generator) -> Selection:
    """IVR or EPIG with the record of select_top_k (the picks' sigma, LP and l(x) logged as for every strategy)."""
    picks, scores, initial = prediction_oriented(strategy, k, covariance, noise, len(candidates_encoded), rng)
    return peer_selection(picks, scores, initial, candidates_encoded, train_encoded, sigma, lp)
