"""Stopping rules: end a run when learning has flattened, judged at each evaluation from the evaluations so far.

A rule reads one signal of every evaluation (musel_ros.run.measures) and decides from the evaluations up to now
alone, so a rule applied afterwards to a finished run's metrics.csv stops where the same rule would have stopped
the run (`stop_at`; scripts/tools/stopping_rules.py measures the rules that way against the oracle stop):

  holdout_plateau      the held-out RMSE's mean over the last `window` evaluations improved on the mean of the
                       `window` before by less than `threshold` (a share); needs --holdout
  prequential_plateau  the same for the prequential RMSE (free: every experience predicted before it is learned)
  max_sigma            the largest sigma over the stop set stayed at or below `threshold` times its value at the
                       first evaluation for `window` evaluations (the model is sure everywhere; Vlachos 2008's
                       "max-confidence" for regression)
  stable_predictions   the stop set's predictions changed by less than `threshold` (units-free, over their spread)
                       between evaluations, `window` times in a row (Bloodgood & Vijay-Shanker 2009's
                       "stabilizing predictions")

`auto`, a run's default, is no rule when the run has a test grid (the paper's protocol runs n_iter iterations) and
otherwise the first rule of AUTO_ORDER that the run can apply: the measured order of docs/PLUG_IN.md's table.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from musel_ros.records import EvaluationRecord

NO_RULE, AUTO_RULE = "none", "auto"
PLATEAU, BELOW_FIRST, BELOW = "plateau", "below_first", "below"


@dataclass(frozen=True)
class RuleKind:
    """A rule: the EvaluationRecord field it reads, its test, and its default window and threshold."""

    signal: str
    test: str
    window: int
    threshold: float
    needs_holdout: bool = False


# Each rule's defaults are its best parameters against the oracle stop over 40 runs (the sphere tasks and both
# examples, 10 seeds each; results/stopping_rules.json, scripts/tools/stopping_rules.py, docs/PLUG_IN.md).
RULES = {
    "holdout_plateau": RuleKind("holdout_rmse", PLATEAU, 8, 0.2, needs_holdout=True),
    "prequential_plateau": RuleKind("prequential_rmse", PLATEAU, 8, 0.1),
    "max_sigma": RuleKind("max_sigma", BELOW_FIRST, 3, 0.3),
    "stable_predictions": RuleKind("prediction_change", BELOW, 3, 0.1),
}
# auto's choice, the first one a run can apply: the plateau rules tie against the oracle (paired Wilcoxon on
# |stop - oracle| over the 40 runs, p = 0.92); the prequential one costs no execution and more of its stops come
# within 5 % of the final RMSE (72 % against 60 %).
AUTO_ORDER = ("prequential_plateau",)
CHOICES = (AUTO_RULE, NO_RULE, *RULES)


@dataclass(frozen=True)
class StopRule:
    """A run's stopping rule with its parameters (name NO_RULE: never stops)."""

    name: str
    window: int = 0
    threshold: float = 0.0

    @classmethod
    def named(cls, name: str, window: int = 0, threshold: float = 0.0, has_grid: bool = True,
              has_holdout: bool = False) -> StopRule:
        """The rule a run names, auto resolved and 0 parameters replaced by the rule's defaults; ValueError for an
        unknown rule or one the run cannot apply."""
        if name not in CHOICES:
            raise ValueError(f"stop_rule must be one of {', '.join(CHOICES)}, got {name!r}")
        if name == AUTO_RULE:
            name = NO_RULE if has_grid else next(r for r in AUTO_ORDER if has_holdout or not RULES[r].needs_holdout)
        if name == NO_RULE:
            return cls(NO_RULE)
        kind = RULES[name]
        if kind.needs_holdout and not has_holdout:
            raise ValueError(f"stop_rule {name} reads the held-out RMSE: give --holdout H")
        return cls(name, window or kind.window, threshold or kind.threshold)

    def reason(self, evaluations: Sequence[EvaluationRecord]) -> str:
        """'' to go on, else why the run stops now, in words."""
        if self.name == NO_RULE:
            return ""
        kind = RULES[self.name]
        values = [v for v in (getattr(e, kind.signal) for e in evaluations) if not math.isnan(v)]
        w, threshold = self.window, self.threshold
        if kind.test == PLATEAU and len(values) >= 2 * w:
            before, last = float(np.mean(values[-2 * w:-w])), float(np.mean(values[-w:]))
            gain = 1.0 - last / before if before > 0 else 0.0
            if gain < threshold:
                return (f"stopped by {self.name}: its mean {kind.signal} over the last {w} evaluations improved by "
                        f"{100 * gain:.1f} % (< {100 * threshold:g} %)")
        if kind.test == BELOW_FIRST and len(values) >= w and max(values[-w:]) <= threshold * values[0]:
            return (f"stopped by {self.name}: the largest sigma of the stop set stayed below {threshold:g} x its "
                    f"first value for {w} evaluations")
        if kind.test == BELOW and len(values) >= w and max(values[-w:]) < threshold:
            return (f"stopped by {self.name}: the stop set's predictions changed by less than {threshold:g} for {w} "
                    "evaluations")
        return ""

    def stop_at(self, evaluations: Sequence[EvaluationRecord]) -> int | None:
        """The iteration at which this rule stops a run with these evaluations (in order), None if it never does."""
        for i, evaluation in enumerate(evaluations):
            if self.reason(evaluations[:i + 1]):
                return evaluation.iteration
        return None

    def describe(self) -> str:
        return self.name if self.name == NO_RULE else f"{self.name} (window {self.window}, threshold " \
                                                      f"{self.threshold:g})"
