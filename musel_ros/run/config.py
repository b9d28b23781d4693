"""RunConfig: one run of Algorithm 1, with the paper's defaults (Sec. 4.1). No torch, no pybullet: `musel-run --help`
and the study read it without loading the model or the simulator."""
from __future__ import annotations

from dataclasses import dataclass

from musel_ros.settings import setting
from musel_ros.strategies import STRATEGIES, check_request
from musel_ros.world.config import ARM_MODES, TASKS, WorldConfig


@dataclass(frozen=True)
class RunConfig:
    """One run of Algorithm 1; defaults from the paper (Sec. 4.1) where it gives them."""

    task: str = setting("one_sphere", f"task: {', '.join(TASKS)}")
    strategy: str = setting("musel", f"selection strategy: {', '.join(STRATEGIES)}")
    seed: int = setting(0, "run seed: initial experiences, model initialisation and every selection")
    n_iter: int = setting(3000, "active-learning iterations (paper: 3000)")
    m_init: int = setting(1, "random experiences before the first iteration (paper: 1)")
    m_cand: int = setting(500, "candidates sampled per iteration (paper: 500)")
    k: int = setting(1, "inputs selected and executed per iteration (paper: 1)")
    eval_every: int = setting(100, "test-RMSE evaluation every this many iterations (and after the last)")
    grid: tuple[int, ...] = setting((), "test grid points per axis (alpha x y); empty: the paper's grid of the task")
    grid_workers: int = setting(2, "worker processes that simulate a missing test grid")
    arm_mode: str = setting("full", f"arm mode of the world: {', '.join(ARM_MODES)}")
    lp_log_every: int = setting(10, "log the LP of every region every this many training rounds (7^3 values)")

    def __post_init__(self):
        self.world_config()  # task and arm_mode: WorldConfig says what is wrong
        check_request(self.strategy, self.m_cand, self.k)
        if self.seed < 0:
            raise ValueError(f"seed must be >= 0, got {self.seed}")
        minimums = {"n_iter": 0, "m_init": 1, "eval_every": 1, "grid_workers": 1, "lp_log_every": 1}
        for name, minimum in minimums.items():
            if getattr(self, name) < minimum:
                raise ValueError(f"{name} must be at least {minimum}, got {getattr(self, name)}")
        if self.grid and (len(self.grid) != 3 or min(self.grid) < 1):
            raise ValueError(f"grid must be 3 positive point counts (alpha x y), got {list(self.grid)}")

    def world_config(self) -> WorldConfig:
        return WorldConfig(task=self.task, arm_mode=self.arm_mode)
