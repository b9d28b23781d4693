"""Region-wise learning progress (paper Sec. 3.4, Eqs. 6-7): the input box split into regions, each region's
history of model errors, and LP from the slope of that history."""
from __future__ import annotations

import math

import numpy as np


def lp_from_slope(slope: np.ndarray, floor: float) -> np.ndarray:
    """Eq. 7: LP = -(2/pi) atan(m) for m <= 0, else the floor; clamped to [floor, 1]."""
    slope = np.asarray(slope, dtype=float)
    lp = np.where(slope <= 0, -(2.0 / math.pi) * np.arctan(slope), floor)
    return np.clip(lp, floor, 1.0)


def history_mean(history: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """Mean of the first `lengths` entries per row (R,); 0 for an empty row."""
    valid = np.arange(history.shape[1])[None, :] < lengths[:, None]
    return np.where(valid, history, 0).sum(1) / np.maximum(lengths, 1)


def history_slope(history: np.ndarray, lengths: np.ndarray) -> np.ndarray:
    """Least-squares slope of E^t against t = 1..n per row; R x p history (oldest first), n = lengths (>= 2)."""
    p = history.shape[1]
    t = np.arange(1, p + 1, dtype=float)[None, :]
    valid = np.arange(p)[None, :] < lengths[:, None]
    n = np.maximum(lengths, 1)[:, None].astype(float)
    t_mean = np.where(valid, t, 0).sum(1, keepdims=True) / n
    e_mean = np.where(valid, history, 0).sum(1, keepdims=True) / n
    dt = np.where(valid, t - t_mean, 0)
    de = np.where(valid, history - e_mean, 0)
    denominator = (dt ** 2).sum(1)
    return np.divide((dt * de).sum(1), denominator, out=np.zeros(len(history)), where=denominator > 0)


class LearningProgress:
    """Region-wise learning progress (Sec. 3.4, Eqs. 6-7); the readings are SelectorConfig's.

    The raw input box is split into equal regions (bins per axis). After each training round, update() receives
    the model's error on every executed input, in insertion order; each region that holds inputs (every_round) or
    that received new inputs since the last update (new_samples) appends E^t(r), the mean error of its inputs, to
    its history (the last `window` kept). With the acquisition reading, append_new() instead receives the new
    samples' errors at acquisition, and each appends its own. LP(r) follows from the least-squares slope over
    t = 1..p, raw or normalized; a region with fewer than `min_history` points has LP = 1 (nothing is known yet,
    so it is not discounted).

    Args:
        lower, upper: corners of the raw input box, shape (D,).
        bins: regions per input dimension, shape (D,).  window: p, history points kept per region.
        floor: LP for a non-decreasing error, and the lower clamp.
        normalization, history, min_history: see SelectorConfig.
    """

    def __init__(self, lower, upper, bins, window: int = 10, floor: float = 1e-4,
                 normalization: str = "none", history: str = "every_round", min_history: int = 2):
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self.bins = np.asarray(bins, dtype=int)
        self.window, self.floor = int(window), float(floor)
        self.normalization, self.history_rule, self.min_history = normalization, history, int(min_history)
        self.n_regions = int(np.prod(self.bins))
        self.history = np.full((self.n_regions, self.window), np.nan)  # oldest first in [:length]
        self.lengths = np.zeros(self.n_regions, dtype=int)
        self.updates = 0
        self.seen = 0  # inputs received by earlier updates (the training set only grows)
        self._values: np.ndarray | None = None  # region_values() since the last change of the histories

    def regions(self, raw: np.ndarray) -> np.ndarray:
        """N x D raw inputs -> N flat region indices (C order over the dimensions); edges fall into the last bin."""
        raw = np.asarray(raw, dtype=float).reshape(-1, len(self.bins))
        scaled = (raw - self.lower) / (self.upper - self.lower) * self.bins
        index = np.clip(np.floor(scaled).astype(int), 0, self.bins - 1)
        return np.ravel_multi_index(index.T, self.bins)

    def update(self, raw: np.ndarray, errors: np.ndarray):
        """Append E^t(r) for every region holding executed inputs (raw: N x D, errors: N)."""
        errors = np.asarray(errors, dtype=float).ravel()
        region = self.regions(raw)
        if len(region) != len(errors):
            raise ValueError(f"{len(region)} inputs but {len(errors)} errors")
        sums = np.bincount(region, weights=errors, minlength=self.n_regions)
        counts = np.bincount(region, minlength=self.n_regions)
        if self.history_rule == "new_samples":
            appending = np.flatnonzero(np.bincount(region[self.seen:], minlength=self.n_regions))
        else:
            appending = np.flatnonzero(counts)
        self.seen = len(region)
        self._append_rows(appending, sums[appending] / counts[appending])
        self.updates += 1

    def append_new(self, raw: np.ndarray, errors: np.ndarray):
        """The acquisition reading: each new sample (raw: N x D, in insertion order) appends its own error at
        acquisition (errors: N; NaN for a sample nobody predicted, such as the initial ones) to its region's history."""
        errors = np.asarray(errors, dtype=float).ravel()
        region = self.regions(raw)
        if len(region) != len(errors):
            raise ValueError(f"{len(region)} inputs but {len(errors)} errors")
        for r, error in zip(region, errors):  # one at a time: a region may receive several in order
            if np.isfinite(error):
                self._append_rows(np.array([r]), np.array([error]))
        self.seen += len(region)
        self.updates += 1

    def _append_rows(self, rows: np.ndarray, values: np.ndarray):
        """Append values[i] to the history of region rows[i] (distinct regions), dropping the oldest point of a
        full history."""
        full = self.lengths[rows] == self.window
        shifted = rows[full]
        self.history[shifted, :-1] = self.history[shifted, 1:]
        self.history[shifted, -1] = values[full]
        growing = rows[~full]
        self.history[growing, self.lengths[growing]] = values[~full]
        self.lengths[growing] += 1
        self._values = None

    def region_values(self) -> np.ndarray:
        """LP of every region, shape (R,) (computed once per change of the histories; read-only)."""
        if self._values is None:
            self._values = self._compute_values()
            self._values.flags.writeable = False
        return self._values

    def _compute_values(self) -> np.ndarray:
        slope = history_slope(self.history, self.lengths)
        if self.normalization == "window_mean":  # slope of E / mean(E) against tau = t / p
            mean = history_mean(self.history, self.lengths)
            slope = np.divide(self.window * slope, mean, out=np.zeros_like(slope), where=mean > 0)
        lp = lp_from_slope(slope, self.floor)
        return np.where(self.lengths >= self.min_history, lp, 1.0)

    def __call__(self, raw: np.ndarray) -> np.ndarray:
        """LP(x) for N x D raw inputs, shape (N,)."""
        return self.region_values()[self.regions(raw)]

    def latest_errors(self) -> np.ndarray:
        """Latest E^t(r) per region (NaN where a region never held an input), shape (R,)."""
        last = np.maximum(self.lengths - 1, 0)
        return np.where(self.lengths > 0, self.history[np.arange(self.n_regions), last], np.nan)
