"""A strategy's score (the product of its factors, paper Eq. 8 for MUSEL), the greedy top-k of Algorithm 1 line 8,
and the record of a selection: its picks with the factors they were taken at (a peer's picks too)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from musel_ros.selection.distance import min_distance
from musel_ros.selection.strategies import LEARNING_PROGRESS, MIN_DISTANCE, SIGMA, factors


@dataclass(frozen=True)
class Selection:
    """The k picks and the factors they were chosen with, plus every candidate's scores before any pick.

    picks: k indices into the candidates.  pick_*: k values each; pick_min_distance is l(x) at the time of the pick
    (distance to the data and to the earlier picks of the batch); pick_utility the strategy's score (a peer's: its
    distance).  candidate_*: C values each."""

    picks: np.ndarray
    pick_sigma: np.ndarray
    pick_min_distance: np.ndarray
    pick_learning_progress: np.ndarray
    pick_utility: np.ndarray
    candidate_min_distance: np.ndarray
    candidate_utility: np.ndarray


def utility(strategy: str, sigma: np.ndarray, distance: np.ndarray, lp: np.ndarray) -> np.ndarray:
    """The strategy's score: the product of its factors (all ones for random), shape (C,)."""
    values = {SIGMA: sigma, MIN_DISTANCE: distance, LEARNING_PROGRESS: lp}
    score = np.ones(len(distance))
    for name in factors(strategy):
        score = score * values[name]
    return score


def select_top_k(strategy: str, k: int, candidates_encoded: np.ndarray, train_encoded: np.ndarray,
                 sigma: np.ndarray, lp: np.ndarray, rng: np.random.Generator) -> Selection:
    """Greedy top-k by the strategy's utility (Algorithm 1, line 8).

    After each pick, l(x) of the remaining candidates is lowered to their distance to the pick, so a batch does
    not cluster where one point would have answered the question. Ties are broken by rng.

    Args:
        candidates_encoded: C x 4.  train_encoded: N x 4.  sigma, lp: C each.  k: 1 <= k <= C.
    """
    n = len(candidates_encoded)
    if not 1 <= k <= n:
        raise ValueError(f"k must be in [1, {n}] for {n} candidates, got {k}")
    sigma, lp = np.asarray(sigma, dtype=float), np.asarray(lp, dtype=float)
    initial_distance = min_distance(candidates_encoded, train_encoded)
    distance = initial_distance.copy()
    tie_order = rng.permutation(n)  # argmax over a random order picks uniformly among equal scores
    available = np.ones(n, dtype=bool)
    picks, pick_distance, pick_utility = [], [], []
    for _ in range(k):
        score = utility(strategy, sigma, distance, lp)
        order = tie_order[available[tie_order]]
        pick = int(order[np.argmax(score[order])])
        picks.append(pick)
        pick_distance.append(distance[pick])
        pick_utility.append(score[pick])
        available[pick] = False
        distance = np.minimum(distance, np.linalg.norm(candidates_encoded - candidates_encoded[pick], axis=1))
    picks = np.array(picks)
    return Selection(picks, sigma[picks], np.array(pick_distance), lp[picks], np.array(pick_utility),
                     initial_distance, utility(strategy, sigma, initial_distance, lp))


def peer_selection(picks: np.ndarray, pick_utility: np.ndarray, candidate_utility: np.ndarray,
                   candidates_encoded: np.ndarray, train_encoded: np.ndarray, sigma: np.ndarray,
                   lp: np.ndarray) -> Selection:
    """A peer's picks with the paper factors they were taken at: sigma, LP and l(x) at the time of each pick."""
    initial_distance = min_distance(candidates_encoded, train_encoded)
    distance, pick_distance = initial_distance.copy(), []
    for pick in picks:
        pick_distance.append(distance[pick])
        distance = np.minimum(distance, np.linalg.norm(candidates_encoded - candidates_encoded[pick], axis=1))
    sigma, lp = np.asarray(sigma, dtype=float), np.asarray(lp, dtype=float)
    return Selection(np.asarray(picks), sigma[picks], np.array(pick_distance), lp[picks], pick_utility,
                     initial_distance, candidate_utility)
