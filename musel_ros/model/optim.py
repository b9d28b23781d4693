"""Adam on the rows of one flat parameter tensor: one row per model of a group."""
from __future__ import annotations

from typing import Sequence

import torch

from musel_ros.model import elementwise


class FlatAdam:
    """Adam (Kingma & Ba 2015) on an R x P tensor, one independent Adam per row (per model): torch.optim.Adam's
    update with its default betas and eps and no weight decay, written out because torch.optim's per-step bookkeeping
    (~130 us) is a tenth of a fused step; its square roots are IEEE's (musel_ros.model.elementwise). Each row counts
    its own steps (a model of a group may skip one), so the bias corrections are R x 1 columns; a row that does not
    step this time is left exactly as it was."""

    BETA1, BETA2, EPS = 0.9, 0.999, 1e-8

    def __init__(self, parameter: torch.Tensor, lr: float):
        self.parameter = parameter
        self.lr = lr
        self.steps = [0] * len(parameter)
        self.exp_avg = torch.zeros_like(parameter)
        self.exp_avg_sq = torch.zeros_like(parameter)

    def step(self, grad: torch.Tensor, active: Sequence[bool] | None = None) -> None:
        """One step of the rows where `active` (default: all) with the gradient rows of grad (R x P)."""
        rows = [r for r in range(len(self.steps)) if active is None or active[r]]
        if not rows:
            return
        for r in rows:
            self.steps[r] += 1
        steps = torch.tensor([self.steps[r] for r in rows], dtype=torch.float64).unsqueeze(-1)
        root_correction = elementwise.sqrt(1.0 - self.BETA2 ** steps).to(self.parameter.dtype)
        step_size = (-self.lr / (1.0 - self.BETA1 ** steps)).to(self.parameter.dtype)
        if len(rows) == len(self.steps):
            self._update(self.parameter, self.exp_avg, self.exp_avg_sq, grad, root_correction, step_size)
            return
        index = torch.tensor(rows)
        parameter, exp_avg, exp_avg_sq = self.parameter[index], self.exp_avg[index], self.exp_avg_sq[index]
        self._update(parameter, exp_avg, exp_avg_sq, grad[index], root_correction, step_size)
        self.parameter[index], self.exp_avg[index], self.exp_avg_sq[index] = parameter, exp_avg, exp_avg_sq

    def _update(self, parameter, exp_avg, exp_avg_sq, grad, root_correction, step_size) -> None:
        exp_avg.lerp_(grad, 1.0 - self.BETA1)
        exp_avg_sq.mul_(self.BETA2).addcmul_(grad, grad, value=1.0 - self.BETA2)
        denom = elementwise.sqrt(exp_avg_sq).div_(root_correction).add_(self.EPS)
        parameter.add_(exp_avg.div(denom).mul_(step_size))

    def state_dict(self, row: int = 0) -> dict:
        """One row's state, in the format of a single model's checkpoint."""
        return {"steps": self.steps[row], "exp_avg": self.exp_avg[row].clone(),
                "exp_avg_sq": self.exp_avg_sq[row].clone()}

    def load_state_dict(self, state: dict, row: int = 0) -> None:
        self.steps[row] = int(state["steps"])
        self.exp_avg[row].copy_(state["exp_avg"])
        self.exp_avg_sq[row].copy_(state["exp_avg_sq"])
