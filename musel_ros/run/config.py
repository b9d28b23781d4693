"""RunConfig: one run of Algorithm 1, with the paper's defaults (Sec. 4.1). No torch, no pybullet: `musel-run --help`
and the study read it without loading the model or the simulator.

A run may override the learner's and the selector's settings (the paper's open choices, e.g.
lp_normalization=window_mean): `settings`, as NAME=VALUE strings. A study names such a run by its label,
`<strategy>@NAME=VALUE+NAME=VALUE` (e.g. musel@lp_normalization=window_mean).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from musel_ros.model.config import ModelConfig
from musel_ros.run.failures import MIN_ATTEMPTS, UNSETTLED_CHOICES, UNSETTLED_FAIL, UNSETTLED_LEARN
from musel_ros.selection.config import SelectorConfig
from musel_ros.run.stopping import AUTO_RULE, CHOICES, NO_RULE, StopRule
from musel_ros.settings import setting
from musel_ros.selection.strategies import STRATEGIES, check_request
from musel_ros.world.config import ARM_MODES, TASKS, WorldConfig

LABEL_SEPARATOR, SETTING_SEPARATOR = "@", "+"
NOT_OVERRIDABLE = ("seed",)  # the model's seed is the run's
NO_GRID = (0,)  # RunConfig.grid of a run without a test grid (--grid none)


def parse_value(field: dataclasses.Field, text: str) -> Any:
    """A setting's value from text, typed like the field's default (tuples: comma-separated)."""
    default = field.default
    if isinstance(default, bool):
        if text.lower() not in ("true", "false"):
            raise ValueError(f"{field.name} takes true or false, got {text!r}")
        return text.lower() == "true"
    if isinstance(default, tuple):
        return tuple(type(default[0])(v) for v in text.split(",")) if default else tuple(text.split(","))
    return type(default)(text)


def split_overrides(settings: tuple[str, ...]) -> tuple[dict, dict]:
    """NAME=VALUE strings -> (ModelConfig overrides, SelectorConfig overrides), typed; ValueError names a
    setting that is unknown, not overridable or badly written."""
    owners = [(ModelConfig, {}), (SelectorConfig, {})]
    for item in settings:
        name, equals, text = item.partition("=")
        if not equals or not name:
            raise ValueError(f"a setting is NAME=VALUE, got {item!r}")
        if name in NOT_OVERRIDABLE:
            raise ValueError(f"{name} is not a run setting: the run's seed sets it")
        for cls, values in owners:
            fields = {f.name: f for f in dataclasses.fields(cls)}
            if name in fields:
                try:
                    values[name] = parse_value(fields[name], text)
                except (TypeError, ValueError) as exc:
                    raise ValueError(f"setting {item!r}: {exc}") from None
                break
        else:
            known = sorted(f.name for cls, _ in owners for f in dataclasses.fields(cls) if f.name not in NOT_OVERRIDABLE)
            raise ValueError(f"unknown setting {name!r}; known: {', '.join(known)}")
    return owners[0][1], owners[1][1]


def label(strategy: str, settings: tuple[str, ...]) -> str:
    """The study's name of a strategy run with settings: strategy@NAME=VALUE+NAME=VALUE (just strategy without)."""
    return strategy + (LABEL_SEPARATOR + SETTING_SEPARATOR.join(settings) if settings else "")


def parse_label(text: str) -> tuple[str, tuple[str, ...]]:
    """label -> (strategy, settings)."""
    strategy, _, rest = text.partition(LABEL_SEPARATOR)
    return strategy, tuple(sorted(rest.split(SETTING_SEPARATOR))) if rest else ()


@dataclass(frozen=True)
class RunConfig:
    """One run of Algorithm 1; defaults from the paper (Sec. 4.1) where it gives them."""

    task: str = setting("one_sphere", f"task: {', '.join(TASKS)}, one of your own as path/to/file.py:NAME or "
                                      "package.module:NAME, or served: the graph's (docs/PLUG_IN.md)")
    strategy: str = setting("musel", f"selection strategy: {', '.join(STRATEGIES)}")
    seed: int = setting(0, "run seed: initial experiences, model initialisation and every selection")
    n_iter: int = setting(3000, "active-learning iterations (paper: 3000)")
    m_init: int = setting(1, "random experiences before the first iteration (paper: 1)")
    m_cand: int = setting(500, "candidates sampled per iteration (paper: 500)")
    k: int = setting(1, "inputs selected and executed per iteration (paper: 1)")
    eval_every: int = setting(100, "test-RMSE evaluation every this many iterations (and after the last)")
    grid: tuple[int, ...] = setting((), "test grid points per input dimension (push tasks: alpha x y); empty: the "
                                        "paper's grid of the task; none (0): no test grid, the run measures by "
                                        "--holdout or the prequential error (musel_ros/run/measures.py)")
    holdout: int = setting(0, "random executions made once before the first iteration and never learned, whose "
                              "RMSE is the curve of a run without a test grid (they count toward the budget); 0: "
                              "none")
    stop_set: int = setting(500, "random inputs, never executed, whose largest sigma and prediction change each "
                                 "evaluation records for the stopping rules")
    stop_rule: str = setting(AUTO_RULE, f"the stopping rule: {', '.join(CHOICES)} ({AUTO_RULE}: {NO_RULE} with a "
                                        "test grid, else the measured best the run can apply; "
                                        "musel_ros/run/stopping.py)")
    stop_window: int = setting(0, "the stopping rule's window, in evaluations; 0: the rule's default")
    stop_threshold: float = setting(0.0, "the stopping rule's threshold; 0: the rule's default")
    grid_workers: int = setting(2, "worker processes that simulate a missing test grid")
    arm_mode: str = setting("full", f"arm mode of the world: {', '.join(ARM_MODES)}")
    lp_log_every: int = setting(10, "log the LP of every region every this many training rounds (7^3 values)")
    marker_candidates: int = setting(50, "candidates per iteration drawn in the viewer markers (the first ones "
                                         "sampled: a uniform subsample; ~80 bytes each in the log; 0: none)")
    execution_retries: int = setting(0, "a failed execution is executed again up to this many times; 0: skipped "
                                        "(logged, not learned; musel_ros/run/failures.py)")
    max_failure_share: float = setting(0.5, f"the run stops once more than this share of its executions failed "
                                            f"(judged after {MIN_ATTEMPTS})")
    unsettled: str = setting(UNSETTLED_LEARN, f"a push that hit its settle cap: {UNSETTLED_LEARN} (its effect is "
                                              f"the position at the cap, as the paper) or {UNSETTLED_FAIL} (a "
                                              "failed execution)")
    budget_executions: int = setting(0, "the run ends cleanly after the iteration in which it has made this many "
                                        "executions (every attempt; the test grid's do not count; "
                                        "musel_ros/run/budget.py); 0: no budget; may be raised on --resume")
    budget_s: float = setting(0.0, "the run ends cleanly after the iteration in which its executions have taken "
                                   "this many seconds (their wall time); 0: no budget; may be raised on --resume")
    settings: tuple[str, ...] = setting((), "NAME=VALUE overrides of the learner's and selector's settings (e.g. "
                                            "lp_normalization=window_mean); on the graph the nodes must run with them")

    def __post_init__(self):
        if self.arm_mode not in ARM_MODES:
            raise ValueError(f"arm_mode must be one of {', '.join(ARM_MODES)}, got {self.arm_mode!r}")
        space = self.task_ref().space()  # an unknown task, or one that does not load, says what is wrong
        # (a served task's space is known only from the graph, which checks the grid: musel_ros.orchestrator)
        check_request(self.strategy, self.m_cand, self.k)
        if self.seed < 0:
            raise ValueError(f"seed must be >= 0, got {self.seed}")
        minimums = {"n_iter": 0, "m_init": 1, "eval_every": 1, "grid_workers": 1, "lp_log_every": 1,
                    "marker_candidates": 0, "execution_retries": 0, "budget_executions": 0, "budget_s": 0,
                    "holdout": 0, "stop_set": 1, "stop_window": 0, "stop_threshold": 0}
        for name, minimum in minimums.items():
            if getattr(self, name) < minimum:
                raise ValueError(f"{name} must be at least {minimum}, got {getattr(self, name)}")
        if self.unsettled not in UNSETTLED_CHOICES:
            raise ValueError(f"unsettled must be one of {', '.join(UNSETTLED_CHOICES)}, got {self.unsettled!r}")
        if not 0 <= self.max_failure_share <= 1:
            raise ValueError(f"max_failure_share must be a share in [0, 1], got {self.max_failure_share}")
        if self.grid and self.grid != NO_GRID and min(self.grid) < 1:
            raise ValueError(f"grid counts must be positive (or one 0: no grid), got {list(self.grid)}")
        if self.has_grid and self.grid and space is not None and len(self.grid) != space.input_dim:
            raise ValueError(f"grid must be {space.input_dim} positive point counts ({' x '.join(space.input_names)}), "
                             f"got {list(self.grid)}")
        self.stopping()  # a known rule
        object.__setattr__(self, "settings", tuple(sorted(self.settings)))
        self.model_config()  # the overrides make valid settings
        selector = self.selector_config()
        if space is not None:
            selector.bins_for(space.input_dim)  # lp_bins fit the task's inputs

    @classmethod
    def from_values(cls, values: dict[str, Any]) -> RunConfig:
        """From plain values (parsed options, a recorded config.yaml's `run`, a goal): lists become tuples.
        ValueError says what is wrong."""
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in values.items()})

    def evaluates_at(self, iteration: int) -> bool:
        """Algorithm 1 evaluates the test RMSE after this iteration (every eval_every, and after the last)."""
        return iteration % self.eval_every == 0 or iteration == self.n_iter

    @property
    def has_grid(self) -> bool:
        """False for --grid none; a task that names no test grid of its own has none either (the run learns that
        from the task: musel_ros.orchestrator)."""
        return self.grid != NO_GRID

    def stopping(self, has_grid: bool = True) -> StopRule:
        """The run's stopping rule, its parameters resolved (auto: none when the run has a test grid)."""
        return StopRule.named(self.stop_rule, self.stop_window, self.stop_threshold, has_grid, self.holdout > 0)

    @property
    def label(self) -> str:
        return label(self.strategy, self.settings)

    def model_config(self) -> ModelConfig:
        """The learner's settings for this run, its family resolved for the task (ModelConfig.for_task)."""
        return dataclasses.replace(ModelConfig(seed=self.seed), **split_overrides(self.settings)[0]).for_task(
            self.task)

    def selector_config(self) -> SelectorConfig:
        return dataclasses.replace(SelectorConfig(), **split_overrides(self.settings)[1])

    def overrides(self) -> dict[str, Any]:
        """Every overridden setting with its typed value."""
        model, progress = split_overrides(self.settings)
        return {**model, **progress}

    def world_config(self) -> WorldConfig:
        """The push world of a push task (ValueError for a task of your own: it has no WorldConfig)."""
        return WorldConfig(task=self.task, arm_mode=self.arm_mode)

    def task_ref(self):
        """The run's task: what it executes and what the run needs to know of it (musel_ros.run.task_refs)."""
        from musel_ros.run.task_refs import task_ref

        return task_ref(self.task, self.arm_mode)

    def lockstep_key(self) -> tuple:
        """What runs must share to run as one lockstep group (musel_ros.run.lockstep): then they ask for the same
        model computations in the same order, on models of the same sizes."""
        return (self.task, self.arm_mode, self.n_iter, self.m_init, self.k, self.eval_every, tuple(self.grid),
                self.holdout, self.stop_set, self.model_config().group_key())
