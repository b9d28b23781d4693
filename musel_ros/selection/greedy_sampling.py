"""GSy and iGS: greedy sampling in the output space, and in the input x output space (Wu, Lin & Huang 2019, "Active
learning for regression using greedy sampling", Information Sciences 474, 90-105).

For a candidate x_n with the model's prediction f(x_n) and the labelled samples (x_m, y_m), m = 1..M:
    GSy: d_n^y  = min_m ||f(x_n) - y_m||                    (their d_nm^y = |f(x_n) - y_m|, minimised over m)
    iGS: d_n^xy = min_m ||x_n - x_m|| * ||f(x_n) - y_m||    (their d_nm^xy = d_nm^x d_nm^y, minimised over m)
and the candidate with the largest distance is queried. GSy looks for outputs unlike any observed one; iGS asks the
same of inputs and outputs together, so that a candidate close to a labelled input scores low whatever it predicts.

Readings (the paper's outputs are scalars; these tasks' effects are vectors):
- multi-output: ||.|| over the outputs is the Euclidean norm of the effect vector in the task's effect units (the
  push tasks scale every effect by one factor, 0.1 m, so in the model's scaled units every distance is this one
  divided by that factor: the same picks; a task of mixed units weighs its effects by their units here);
- the input distance is the one MD uses (musel_ros.selection.distance.min_distance, in the encoded input space);
- a batch (k > 1) is chosen greedily: a pick joins the labelled set with its prediction as its output, so the next
  pick is far from it too. scikit-activeml's GreedySamplingTarget (methods "GSy" and "GSi") does the same, and
  tests/test_greedy_sampling.py checks these picks against it.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial.distance import cdist

from musel_ros.selection.strategies import GREEDY_SAMPLING
from musel_ros.selection.utility import Selection, peer_selection


def _squared_pair_distances(method: str, x_from: np.ndarray, y_from: np.ndarray, x_to: np.ndarray,
                            y_to: np.ndarray) -> np.ndarray:
    """(d_nm^y)^2 (method "y") or (d_nm^xy)^2 (method "xy") between every row of the first pair and of the second.
    Squared, because the minimum and the ranking are the same and a product of squares needs no square roots
    (a third of iGS's time at n = 3000, C = 500)."""
    distance = cdist(y_from, y_to, "sqeuclidean")
    if "x" in method:
        distance *= cdist(x_from, x_to, "sqeuclidean")
    return distance


def greedy_sampling(strategy: str, k: int, candidates: np.ndarray, predicted: np.ndarray, train: np.ndarray,
                    observed: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The k picks of GSy or iGS, their scores when picked, and every candidate's score before the first pick.

    Args:
        strategy: "gsy" or "igs".  candidates: C x D encoded inputs, predicted: C x E their predicted effects.
        train: N x D encoded inputs, observed: N x E their effects.  rng: breaks ties (uniformly among equal scores).
    With no labelled samples every score is infinite: the first pick is uniform, the later ones spread out."""
    method = GREEDY_SAMPLING[strategy]
    candidates, predicted = np.asarray(candidates, dtype=float), np.asarray(predicted, dtype=float)
    n = len(candidates)
    if not 1 <= k <= n:
        raise ValueError(f"k must be in [1, {n}] for {n} candidates, got {k}")
    if len(train):
        score = _squared_pair_distances(method, candidates, predicted, np.asarray(train, dtype=float),
                                        np.asarray(observed, dtype=float)).min(axis=1)
    else:
        score = np.full(n, np.inf)
    initial = np.sqrt(score)
    tie_order = rng.permutation(n)
    available = np.ones(n, dtype=bool)
    picks, pick_scores = [], []
    for _ in range(k):
        order = tie_order[available[tie_order]]
        pick = int(order[np.argmax(score[order])])
        picks.append(pick)
        pick_scores.append(score[pick])
        available[pick] = False
        to_pick = _squared_pair_distances(method, candidates, predicted, candidates[pick:pick + 1],
                                          predicted[pick:pick + 1])
        score = np.minimum(score, to_pick[:, 0])
    return np.array(picks), np.sqrt(pick_scores), initial


def select_by_greedy_sampling(strategy: str, k: int, candidates_encoded: np.ndarray, train_encoded: np.ndarray,
                              sigma: np.ndarray, lp: np.ndarray, predicted: np.ndarray, observed: np.ndarray,
                              rng: np.random.Generator) -> Selection:
    """GSy or iGS (musel_ros.selection.greedy_sampling) with the record of select_top_k: the picks' sigma, LP and l(x) at the
    time of each pick are logged as for the paper strategies, although these strategies rank by none of them.

    Args: as select_top_k, and predicted: C x E the candidates' predicted effects, observed: N x E the training
    effects."""
    picks, scores, initial = greedy_sampling(strategy, k, candidates_encoded, predicted, train_encoded, observed, rng)
    return peer_selection(picks, scores, initial, candidates_encoded, train_encoded, sigma, lp)
