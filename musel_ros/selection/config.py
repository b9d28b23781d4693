"""The selector's settings: the learning-progress and MD readings of the paper and the peers' reference inputs, as
named parameters (no numpy math,
no scipy: the run configuration and the CLI read them)."""
from __future__ import annotations

from dataclasses import dataclass

from musel_ros.settings import setting

LP_NORMALIZATIONS = ("none", "window_mean")
LP_HISTORIES = ("every_round", "new_samples", "acquisition")
MD_SPACES = ("unit_box", "metres")


@dataclass(frozen=True)
class SelectorConfig:
    """The selector's settings; defaults from the paper (Sec. 4.1) where it gives them.

    The paper (Sec. 3.4): "Last p average RMSE errors for each region r_i are kept (E^t(r_i)), and are used to make
    a linear fit against t=1,2,..,p so that E^t(r_i) ~ m_i t + c_i ... LP is mapped to [1e-4, 1], so that it reflects
    the (normalized) error reduction rate when the error is decreasing" (Eq. 7: LP = -(2/pi) arctan(m_i) for
    m_i <= 0). It leaves open what is normalized and when a region's history grows; both are parameters:
      lp_normalization  none: m_i is the raw slope in metres per round (the literal Eq. 7; at metre-scale errors it
                        puts LP near 1e-3 for any decrease); window_mean: m_i is the slope of E^t / mean(E over the
                        window) against tau = t / p, i.e. p * m / mean(E): units-free (a linear halving over the
                        window gives LP ~ 0.41 in metres or millimetres).
      lp_history        every_round: every region holding data appends E^t after every training round;
                        new_samples: only regions that received a new sample since their last append do;
                        acquisition: not the training error at all, but each new sample's error at acquisition,
                        ||f(x) - y|| with f the model that picked x, before it trained on x: the error on new
                        samples whose decrease the learning-progress literature the paper builds on calls
                        progress (Oudeyer, Kaplan & Hafner 2007, IAC; explauto's interest models). A region's
                        history then holds its last p new samples' errors, one point per sample.
      lp_min_history    history points a region needs before its LP is fitted (LP = 1 before).
    MD (Eq. 5: "the minimum distance to the set of training inputs", x = (sin a, cos a, pos_x, pos_y), Sec. 4.1)
    leaves the scale of x open:
      md_space          unit_box: linear inputs scaled to [0, 1] over their bounds (the model's input);
                        metres: linear inputs in their own units (metres for the push tasks), as the paper writes x.
    LP regions split the raw input box into lp_bins equal cells per input dimension: the paper's 7 x 7 x 7 over
    (alpha, pos_x, pos_y) is the default of one value, 7, for every dimension of any task.
    Beyond the paper, IVR and EPIG (musel_ros.selection.prediction_oriented) measure what a candidate tells about
    the predictions at reference_inputs inputs drawn from the task's input distribution for every selection.
    """

    lp_bins: tuple[int, ...] = setting((7,), "LP regions per input dimension: one count for every dimension, or "
                                             "one per dimension (paper: 7 x 7 x 7)")
    lp_window: int = setting(10, "p: error-history points per region used for the LP slope")
    lp_floor: float = setting(1e-4, "LP when the error does not decrease (and the lower clamp)")
    lp_normalization: str = setting("none", f"what Eq. 7 is applied to: {' | '.join(LP_NORMALIZATIONS)} "
                                            "(none: raw slope in m/round; window_mean: slope / window mean * p)")
    lp_history: str = setting("every_round", f"when a region's error history grows, and with what: "
                                             f"{' | '.join(LP_HISTORIES)} (acquisition: each new sample's error "
                                             "before the model trained on it)")
    lp_min_history: int = setting(2, "history points before a region's LP is fitted (LP = 1 before)")
    md_space: str = setting("unit_box", f"space MD (Eq. 5) is measured in: {' | '.join(MD_SPACES)} (unit_box: sin and "
                                        "cos of angles, linear inputs scaled to [0, 1]; metres: in their units)")
    reference_inputs: int = setting(100, "inputs drawn from the task's input distribution at which ivr and epig "
                                         "measure the predictions a candidate informs")

    def bins_for(self, input_dim: int) -> tuple[int, ...]:
        """The LP regions per dimension of a task with input_dim inputs; ValueError when lp_bins does not fit."""
        if len(self.lp_bins) == 1:
            return self.lp_bins * input_dim
        if len(self.lp_bins) != input_dim:
            raise ValueError(f"lp_bins has {len(self.lp_bins)} counts {list(self.lp_bins)}, the task has {input_dim} "
                             "input dimensions: give one count, or one per dimension")
        return self.lp_bins

    def __post_init__(self):
        if not self.lp_bins or min(self.lp_bins) < 1:
            raise ValueError(f"lp_bins must be positive integers (one, or one per input dimension), got {self.lp_bins}")
        if self.lp_window < 2:
            raise ValueError(f"lp_window must be at least 2 (a slope needs two points), got {self.lp_window}")
        if not 0 < self.lp_floor <= 1:
            raise ValueError(f"lp_floor must be in (0, 1], got {self.lp_floor}")
        if self.lp_normalization not in LP_NORMALIZATIONS:
            raise ValueError(f"lp_normalization must be one of {', '.join(LP_NORMALIZATIONS)}, "
                             f"got {self.lp_normalization!r}")
        if self.lp_history not in LP_HISTORIES:
            raise ValueError(f"lp_history must be one of {', '.join(LP_HISTORIES)}, got {self.lp_history!r}")
        if self.md_space not in MD_SPACES:
            raise ValueError(f"md_space must be one of {', '.join(MD_SPACES)}, got {self.md_space!r}")
        if self.reference_inputs < 1:
            raise ValueError(f"reference_inputs must be at least 1, got {self.reference_inputs}")
        if not 2 <= self.lp_min_history <= self.lp_window:
            raise ValueError(f"lp_min_history must be in [2, lp_window={self.lp_window}], got {self.lp_min_history}")
