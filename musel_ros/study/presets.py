"""Study presets (paper Sec. 4.1): which tasks x strategies x seeds to run, for how many iterations, on which test
grid; `customize` overrides any of it (the CLI's --tasks --strategies --seeds --n-iter --eval-every --grid)."""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Callable, Sequence

from musel_ros.run.config import RunConfig, parse_label
from musel_ros.run.folder import safe_name
from musel_ros.selection.strategies import PAPER_STRATEGIES, STRATEGIES
from musel_ros.study import StudyError
from musel_ros.run.task_refs import is_spec
from musel_ros.world.config import TASKS


DEFAULT_GROUP_SIZE = 10   # runs per lockstep group: results/bench_study.json, the cost per run-iteration at 10 is
                          # ~0.6 of a run alone (training ~0.3) and hardly falls further


@dataclass(frozen=True)
class Preset:
    """What a study runs: plan[task][strategy] = number of seeds (seeds 0..n-1), shared run settings.

    grid: test-grid points per axis (alpha x y) for every task; () = the paper's grid of each task.
    k: inputs selected and executed per iteration (a batch; 1 in the paper).
    """

    name: str
    plan: dict
    n_iter: int
    eval_every: int
    grid: tuple[int, ...] = ()
    lp_log_every: int = 10
    description: str = ""
    k: int = 1

    def runs(self) -> list[RunConfig]:
        """One RunConfig per run, in plan order (tasks, then strategies, then seeds)."""
        configs = []
        for task, strategies in self.plan.items():
            for strategy, n_seeds in strategies.items():
                for seed in range(n_seeds):
                    configs.append(run_config(self, task, strategy, seed))
        return configs

    def to_dict(self) -> dict:
        return {"name": self.name, "description": self.description, "n_iter": self.n_iter,
                "eval_every": self.eval_every, "grid": list(self.grid), "lp_log_every": self.lp_log_every,
                "k": self.k, "plan": {t: dict(s) for t, s in self.plan.items()}}


def run_config(preset: Preset, task: str, strategy: str, seed: int) -> RunConfig:
    """The run of one plan entry; `strategy` is a label: a strategy, or strategy@NAME=VALUE+... (a variant)."""
    base, settings = parse_label(strategy)
    grid = () if is_spec(task) else tuple(preset.grid)  # a task of your own: its own test grid
    try:
        return RunConfig(task=task, strategy=base, settings=settings, seed=seed, n_iter=preset.n_iter,
                         eval_every=preset.eval_every, grid=grid, grid_workers=1,
                         lp_log_every=preset.lp_log_every, k=preset.k)
    except ValueError as exc:
        raise StudyError(str(exc)) from None


def run_id(config: RunConfig) -> str:
    """<task's name>-<label>-s<seed>: a task of your own by its name (never its spec), in safe characters."""
    task = safe_name(config.task_ref().name) if is_spec(config.task) else config.task
    return f"{task}-{config.label}-s{config.seed}"


PAPER_TWO_SPHERE_STRATEGIES = ("random", "md", "musel")   # the paper's Fig. 5: the two-sphere task ran these
PAPER_TASKS = ("one_sphere", "two_sphere")


def preset_paper() -> Preset:
    """The paper's protocol (Sec. 4.1) as the paper ran it: 10 seeds, 3000 iterations, paper grids; one sphere with
    all eight strategies, two spheres with random, md and musel (Figs. 3-5, Table 1).

    110 runs. `musel-study run --preset paper --dry-run` prints the estimate from the measured cost model
    (musel_ros/study/cost_model.json, `musel-study calibrate`); docs/STUDIES.md gives the measured wall time.
    """
    plan = {"one_sphere": {s: 10 for s in PAPER_STRATEGIES}, "two_sphere": {s: 10 for s in PAPER_TWO_SPHERE_STRATEGIES}}
    return Preset("paper", plan, n_iter=3000, eval_every=100, description=_first_line(preset_paper))


def preset_paper_full() -> Preset:
    """The paper's protocol with all eight strategies on both tasks: 160 runs (the 110 of `paper` and 50 more)."""
    return Preset("paper-full", {task: {s: 10 for s in PAPER_STRATEGIES} for task in PAPER_TASKS}, n_iter=3000,
                  eval_every=100, description=_first_line(preset_paper_full))


def preset_quick() -> Preset:
    """The paper's comparisons in under an hour on this 2-core machine: 1000 iterations, eval every 50, paper grids.

    one_sphere: random, md, musel x 5 seeds; sigma, lp, musel-no-sigma, musel-no-lp, musel-no-md x 3 seeds.
    two_sphere: random, md, musel x 5 seeds. 45 runs.

    `musel-study run --preset quick --dry-run` prints the estimate for what is left to run (test grids not yet
    cached included).
    """
    core = ("random", "md", "musel")
    others = ("sigma", "lp", "musel-no-sigma", "musel-no-lp", "musel-no-md")
    one = {s: 5 for s in core}
    one.update({s: 3 for s in others})
    plan = {"one_sphere": {s: one[s] for s in PAPER_STRATEGIES}, "two_sphere": {s: 5 for s in core}}
    return Preset("quick", plan, n_iter=1000, eval_every=50, description=_first_line(preset_quick))


def preset_box() -> Preset:
    """Beyond the paper: the box task (4 inputs: alpha, x, y, contact offset; 3 effects: dx, dy, turn) with
    random, md and musel x 5 seeds at the quick budget (1000 iterations, eval every 50, the box's 9x12x12x5 grid).
    15 runs, one lockstep group per strategy pair of workers: about 10 min on this 2-core machine."""
    return Preset("box", {"box": {s: 5 for s in PAPER_TWO_SPHERE_STRATEGIES}}, n_iter=1000, eval_every=50,
                  description=_first_line(preset_box))


FIELD_STRATEGIES = ("random", "md", "musel", "gsy", "igs", "lcmd", "bait", "maxdet", "kmeanspp", "ivr",
                    "epig")  # docs/FIELD.md
FIELD_SEEDS = 10
CLOSE_CALL_SEEDS = {"musel": 20, "igs": 20}  # MUSEL vs iGS was unresolved on 10 seeds (docs/FIELD.md)
FIELD_LP_LABEL = "musel@lp_history=acquisition"                              # LP on new samples (IAC)


def _field_plan() -> dict[str, int]:
    return {s: CLOSE_CALL_SEEDS.get(s, FIELD_SEEDS) for s in FIELD_STRATEGIES}


def preset_field_one_sphere() -> Preset:
    """MUSEL against the field on one sphere: random, md, musel, gsy, igs, lcmd, bait, maxdet, kmeanspp, ivr, epig
    x 10 seeds, musel and igs x 20, the paper's protocol (3000 iterations, eval every 100, paper grid): 130 runs
    (docs/FIELD.md says which parts ran when)."""
    return Preset("field-one-sphere", {"one_sphere": _field_plan()}, n_iter=3000, eval_every=100,
                  description=_first_line(preset_field_one_sphere))


def preset_field_two_sphere() -> Preset:
    """MUSEL against the field on two spheres: the strategies, seeds and protocol of field-one-sphere, 130 runs."""
    return Preset("field-two-sphere", {"two_sphere": _field_plan()}, n_iter=3000, eval_every=100,
                  description=_first_line(preset_field_two_sphere))


def preset_field_lp() -> Preset:
    """musel with LP measured on new samples (lp_history=acquisition) x 10 seeds on both sphere tasks, the paper's
    protocol: 20 runs, paired by seed with the musel runs of field-one-sphere and field-two-sphere."""
    return Preset("field-lp", {task: {FIELD_LP_LABEL: 10} for task in PAPER_TASKS}, n_iter=3000, eval_every=100,
                  description=_first_line(preset_field_lp))


# The box leg's first five were recorded when every task learned with the SVDKL (their records predate the `model`
# setting); the box's default is now `auto`, so the selectors added since name the SVDKL, or they would rank against
# another model than the five they join (`model=svdkl` on the box gives bitwise the records' evaluations).
BOX_FIELD_STRATEGIES = ("random", "md", "musel", "igs", "lcmd", "maxdet@model=svdkl", "kmeanspp@model=svdkl",
                        "ivr@model=svdkl", "epig@model=svdkl")


def preset_field_box() -> Preset:
    """The field on the box (4 inputs, 3 effects), every run on the SVDKL: random, md, musel, igs, lcmd, maxdet,
    kmeanspp, ivr, epig x 10 seeds, 1000 iterations, eval every 50 (the box preset's budget): 90 runs."""
    return Preset("field-box", {"box": {s: FIELD_SEEDS for s in BOX_FIELD_STRATEGIES}}, n_iter=1000,
                  eval_every=50, description=_first_line(preset_field_box))


def preset_field_batch() -> Preset:
    """Batches, what LCMD and BAIT were made for: one sphere, k = 10 inputs per iteration for 300 iterations (3000
    samples), random, md, musel, lcmd, bait x 10 seeds, eval every 10 iterations (100 samples): 50 runs."""
    return Preset("field-batch", {"one_sphere": {s: 10 for s in ("random", "md", "musel", "lcmd", "bait")}},
                  n_iter=300, eval_every=10, k=10, description=_first_line(preset_field_batch))


PRESETS: dict[str, Callable[[], Preset]] = {"quick": preset_quick, "paper": preset_paper,
                                            "paper-full": preset_paper_full, "box": preset_box,
                                            "field-one-sphere": preset_field_one_sphere,
                                            "field-two-sphere": preset_field_two_sphere,
                                            "field-lp": preset_field_lp, "field-box": preset_field_box,
                                            "field-batch": preset_field_batch}


def _first_line(fn) -> str:
    return fn.__doc__.strip().splitlines()[0]


def get_preset(name: str) -> Preset:
    try:
        return PRESETS[name]()
    except KeyError:
        raise StudyError(f"unknown preset {name!r}; valid: {', '.join(PRESETS)}") from None


def customize(preset: Preset, tasks: Sequence[str] | None = None, strategies: Sequence[str] | None = None,
              seeds: int | None = None, n_iter: int | None = None, eval_every: int | None = None,
              grid: Sequence[int] | None = None, lp_log_every: int | None = None) -> Preset:
    """The preset with overrides. tasks: run only these (a task not in the preset needs strategies); strategies:
    every task runs exactly these (seeds as in the preset for that task and strategy, else its largest count);
    seeds: every (task, strategy) runs seeds 0..seeds-1; the rest replace the shared settings."""
    for task in tasks or ():
        if task not in TASKS and not is_spec(task):
            raise StudyError(f"unknown task {task!r}; valid: {', '.join(TASKS)}, or one of your own as "
                             "path/to/file.py:NAME or package.module:NAME")
    for strategy in strategies or ():
        if parse_label(strategy)[0] not in STRATEGIES:
            raise StudyError(f"unknown strategy {strategy!r}; valid: {', '.join(STRATEGIES)}")
    if seeds is not None and seeds < 1:
        raise StudyError(f"seeds must be at least 1, got {seeds}")
    default_seeds = max((n for s in preset.plan.values() for n in s.values()), default=1)
    plan = {}
    for task in (tasks or list(preset.plan)):
        base = preset.plan.get(task)
        if base is None and not strategies:
            raise StudyError(f"task {task} is not in preset {preset.name}: name its strategies with --strategies")
        base = base or {}
        chosen = {s: base.get(s, default_seeds) for s in strategies} if strategies else dict(base)
        if seeds is not None:
            chosen = {s: seeds for s in chosen}
        plan[task] = chosen
    changed = dataclasses.replace(
        preset, plan=plan,
        n_iter=preset.n_iter if n_iter is None else n_iter,
        eval_every=preset.eval_every if eval_every is None else eval_every,
        grid=preset.grid if grid is None else tuple(grid),
        lp_log_every=preset.lp_log_every if lp_log_every is None else lp_log_every)
    if changed.n_iter < 1:
        raise StudyError(f"n_iter must be at least 1, got {changed.n_iter}")
    changed.runs()  # validates every run's settings
    return changed
