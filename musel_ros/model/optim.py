"""Adam on one flat parameter tensor."""
from __future__ import annotations

import math

import torch


class FlatAdam:
    """Adam (Kingma & Ba 2015) on one flat tensor: torch.optim.Adam's update with its default betas and eps and no
    weight decay, written out because torch.optim's per-step bookkeeping (~130 us) is a tenth of a fused step."""

    BETA1, BETA2, EPS = 0.9, 0.999, 1e-8

    def __init__(self, parameter: torch.Tensor, lr: float):
        self.parameter = parameter
        self.lr = lr
        self.steps = 0
        self.exp_avg = torch.zeros_like(parameter)
        self.exp_avg_sq = torch.zeros_like(parameter)

    def step(self, grad: torch.Tensor) -> None:
        self.steps += 1
        self.exp_avg.lerp_(grad, 1.0 - self.BETA1)
        self.exp_avg_sq.mul_(self.BETA2).addcmul_(grad, grad, value=1.0 - self.BETA2)
        denom = self.exp_avg_sq.sqrt().div_(math.sqrt(1.0 - self.BETA2 ** self.steps)).add_(self.EPS)
        self.parameter.addcdiv_(self.exp_avg, denom, value=-self.lr / (1.0 - self.BETA1 ** self.steps))

    def state_dict(self) -> dict:
        return {"steps": self.steps, "exp_avg": self.exp_avg.clone(), "exp_avg_sq": self.exp_avg_sq.clone()}

    def load_state_dict(self, state: dict) -> None:
        self.steps = int(state["steps"])
        self.exp_avg.copy_(state["exp_avg"])
        self.exp_avg_sq.copy_(state["exp_avg_sq"])
