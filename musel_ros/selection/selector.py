"""The selection step of Algorithm 1 (lines 6-8) in two phases around a learner it does not own: the selector node
and the in-process backend drive it alike, so both select identically for the same data and seed."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from musel_ros.records import LearningProgressRecord
from musel_ros.selection.config import SelectorConfig
from musel_ros.selection.greedy_sampling import select_by_greedy_sampling
from musel_ros.selection.learning_progress import LearningProgress
from musel_ros.selection.prediction_oriented import select_by_prediction
from musel_ros.selection.strategies import GREEDY_SAMPLING, KERNEL_BATCH, PREDICTION_ORIENTED, check_request
from musel_ros.selection.utility import Selection, peer_selection, select_top_k


def select_by_kernel_batch(strategy: str, k: int, candidates_encoded: np.ndarray, train_encoded: np.ndarray,
                           sigma: np.ndarray, lp: np.ndarray, candidate_features: np.ndarray,
                           train_features: np.ndarray, rng: np.random.Generator) -> Selection:
    """A kernel-batch peer (musel_ros.selection.kernel_batch) with the record of select_top_k. The library gives picks, not scores:
    a pick's utility is its rank in the batch counted down (k for the first, 1 for the last), and a candidate's
    utility before the picks is NaN (it has none)."""
    from musel_ros.selection.kernel_batch import kernel_batch

    picks = kernel_batch(strategy, k, candidate_features, train_features, rng)
    return peer_selection(picks, np.arange(k, 0, -1, dtype=float), np.full(len(candidates_encoded), np.nan),
                          candidates_encoded, train_encoded, sigma, lp)


@dataclass(frozen=True)
class PendingSelection:
    """A selection between its two phases: the candidates drawn, waiting for their sigma.

    candidates: C x D raw.  reference: R x D raw, the inputs IVR and EPIG measure the predictions at (0 rows for the
    other strategies).  train_raw: N x D, the data MD is measured to; train_effects: N x E, its effects (what GSy
    and iGS measure predictions against).  rng: the request's Generator, already advanced by the candidate and
    reference draws (the ranking breaks ties with it).  lp_updated: this begin made an LP update (publish or log a
    snapshot)."""

    strategy: str
    k: int
    candidates: np.ndarray
    reference: np.ndarray
    train_raw: np.ndarray
    train_effects: np.ndarray
    rng: np.random.Generator
    lp_updated: bool

    def joint_inputs(self) -> np.ndarray:
        """The rows the learner's joint covariance is asked at: the candidates, then the reference inputs."""
        return np.concatenate([self.candidates, self.reference])


class Selector:
    """The selection step of Algorithm 1 (lines 6-8) around a learner it does not own, in two phases.

    The selector node (which awaits the learner over ROS between the phases) and the in-process backend drive the
    same sequence, so both select identically for the same data and seed:
        pending = begin(strategy, m_cand, k, seed, round, train_raw, errors, train_effects)  # LP, candidates
        sigma, mean = <the learner's prediction at pending.candidates>
        features    = <the learner's features at pending.candidates and train_raw>, if needs_features(strategy)
        covariance  = <the learner's joint covariance at pending.joint_inputs()>, if needs_covariance(strategy)
        finish(pending, sigma, mean, features, covariance) -> (Selection, the candidates' LP)
    """

    def __init__(self, task_space, config: SelectorConfig = SelectorConfig()):
        self.task_space, self.config = task_space, config
        self.round = 0
        self.progress = self._new_progress()
        self.predicted: dict[bytes, np.ndarray] = {}  # the last selection's picks (raw row bytes) -> their prediction

    def _new_progress(self) -> LearningProgress:
        c = self.config
        return LearningProgress(self.task_space.lower, self.task_space.upper, c.bins_for(self.task_space.input_dim),
                                c.lp_window, c.lp_floor, c.lp_normalization, c.lp_history, c.lp_min_history)

    def observe(self, round_: int, train_raw: np.ndarray, errors: np.ndarray,
                train_effects: np.ndarray | None = None) -> bool:
        """Take the learner's per-sample errors after `round_` (and, for the acquisition reading, the training
        effects, N x E); True when they made a new LP update."""
        if round_ < self.round:  # the learner was reset: its old error history no longer applies
            self.progress, self.round, self.predicted = self._new_progress(), 0, {}
        if round_ == self.round:
            return False
        if self.config.lp_history == "acquisition":
            if train_effects is None:
                raise ValueError("the acquisition reading of LP needs the training effects")
            new = slice(self.progress.seen, None)
            self.progress.append_new(train_raw[new], self.acquisition_errors(train_raw[new], train_effects[new]))
        else:
            self.progress.update(train_raw, errors)
        self.round = round_
        return True

    def acquisition_errors(self, raw: np.ndarray, effects: np.ndarray) -> np.ndarray:
        """||f(x) - y|| of new samples with f(x) the prediction the model made when this selector picked x, before
        it was trained on it; NaN for a sample this selector did not pick (the initial ones)."""
        errors = np.full(len(raw), np.nan)
        for i, (row, effect) in enumerate(zip(np.asarray(raw, dtype=float), effects)):
            predicted = self.predicted.get(row.tobytes())
            if predicted is not None:
                errors[i] = np.linalg.norm(predicted - effect)
        return errors

    def begin(self, strategy: str, m_cand: int, k: int, seed: int, round_: int, train_raw: np.ndarray,
              errors: np.ndarray, train_effects: np.ndarray) -> PendingSelection:
        """Phase one: check the request, update LP with the learner's errors after `round_` (N, one per row of
        train_raw; train_effects: N x E), draw m_cand candidates with the request's seed (and, for IVR and EPIG,
        reference_inputs reference inputs after them). Raises ValueError for a bad request."""
        check_request(strategy, m_cand, k, seed)
        effects = np.asarray(train_effects, dtype=float).reshape(len(train_raw), self.task_space.effect_dim)
        updated = self.observe(round_, train_raw, errors, effects)
        rng = np.random.default_rng(seed)
        candidates = self.task_space.sample(m_cand, rng)
        reference = self.task_space.sample(self.config.reference_inputs if needs_covariance(strategy) else 0, rng)
        return PendingSelection(strategy, k, candidates, reference, train_raw, effects, rng, updated)

    def finish(self, pending: PendingSelection, sigma: np.ndarray, mean: np.ndarray,
               features: tuple[np.ndarray, np.ndarray] | None = None,
               covariance: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[Selection, np.ndarray]:
        """Phase two: the selection with the candidates' sigma (C,) and predicted effects (mean, C x E); for the
        kernel-batch peers the learner's features (of the candidates, C x F, and of train_raw, N x F); for IVR and
        EPIG its joint covariance at pending.joint_inputs() (latent, E x M x M, and the noise variances, E, effect
        units: EffectLearner.joint_covariance); and the candidates' LP (C,)."""
        lp = self.progress(pending.candidates)
        mean = np.asarray(mean, dtype=float).reshape(len(pending.candidates), self.task_space.effect_dim)
        unit_box = self.config.md_space == "unit_box"
        candidates, train = (self.task_space.encode(raw, unit_box) for raw in (pending.candidates, pending.train_raw))
        if pending.strategy in GREEDY_SAMPLING:
            selection = select_by_greedy_sampling(pending.strategy, pending.k, candidates, train, sigma, lp, mean,
                                                  pending.train_effects, pending.rng)
        elif pending.strategy in KERNEL_BATCH:
            if features is None:
                raise ValueError(f"{pending.strategy} selects in the learner's feature space: finish needs features")
            selection = select_by_kernel_batch(pending.strategy, pending.k, candidates, train, sigma, lp, *features,
                                               pending.rng)
        elif pending.strategy in PREDICTION_ORIENTED:
            if covariance is None:
                raise ValueError(f"{pending.strategy} selects from the learner's joint posterior: finish needs "
                                 "its covariance")
            selection = select_by_prediction(pending.strategy, pending.k, candidates, train, sigma, lp, *covariance,
                                             pending.rng)
        else:
            selection = select_top_k(pending.strategy, pending.k, candidates, train, sigma, lp, pending.rng)
        self.predicted = {pending.candidates[pick].tobytes(): mean[pick] for pick in selection.picks}
        return selection, lp


def needs_features(strategy: str) -> bool:
    """Whether a strategy's selection needs the learner's features (Selector.finish's `features`)."""
    return strategy in KERNEL_BATCH


def needs_covariance(strategy: str) -> bool:
    """Whether a strategy's selection needs the learner's joint covariance (Selector.finish's `covariance`)."""
    return strategy in PREDICTION_ORIENTED


def learning_progress_record(selector: Selector) -> LearningProgressRecord:
    """The selector's LP state now (for the log and the live topic)."""
    p = selector.progress
    return LearningProgressRecord(selector.round, tuple(int(b) for b in p.bins), p.region_values(),
                                  p.latest_errors(), p.lengths.copy())
