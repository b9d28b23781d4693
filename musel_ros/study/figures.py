"""The paper's figures from a study folder: RMSE curves (Fig. 3 left/right, Fig. 5), sampling histograms
(Fig. 4), boundary counts (Table 1) and LP profiles (Fig. 2), and the field's RMSE curves of each task with peer
strategies (docs/FIELD.md), each PNG with the CSV of its numbers next to it."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from musel_ros.run.config import parse_label
from musel_ros.run.folder import RunFolder, safe_name
from musel_ros.selection.strategies import PEER_STRATEGIES, STRATEGIES
from musel_ros.study import StudyError
from musel_ros.study.aggregate import EFFECTS_COLUMNS, effect_rows, summarize
from musel_ros.study.tables import RunInfo, completed_runs, require_study, write_csv
from musel_ros.study.analysis import (BOUNDARY_BAND_M, BOUNDARY_COLUMNS, BOUNDARY_PAIRED_COLUMNS, BOUNDARY_PAIRS,
                                      BOUNDARY_STRATEGIES, HISTOGRAM_BINS, LP_BINS_PER_AXIS, LP_PROFILE_COLUMNS,
                                      LP_PROFILE_REGIONS, boundary_counts, boundary_counts_per_seed, boundary_paired,
                                      lp_profiles, lp_region_bounds, sampling_histogram)
from musel_ros.task.units import METRE, display
from musel_ros.world.config import TASKS

FIGURES_DIR = "figures"
SINGLE_MEASURE = ("random", "sigma", "lp", "md", "musel")          # Fig. 3 left
ABLATIONS = ("musel-no-sigma", "musel-no-lp", "musel-no-md", "musel")  # Fig. 3 right
TWO_SPHERE_COMPARISON = ("random", "md", "musel")                    # Fig. 5
HISTOGRAM_STRATEGIES = ("random", "musel")                           # Fig. 4
LP_PROFILE_STRATEGY = "lp"
FIELD = ("random", "md", "musel", *PEER_STRATEGIES)                 # docs/FIELD.md (issue 21)
FIELD_BOUNDARY_PAIRS = tuple((s, "musel") for s in FIELD if s != "musel")  # each against MUSEL, as the leaderboard
VARIANT_STYLES = ("-", "--", ":", "-.")   # a strategy's variants: same colour, another line and marker
VARIANT_MARKERS = ("o", "s", "^", "v", "D")
COLORS = {"musel": "black", "random": "tab:gray", "sigma": "tab:red", "lp": "tab:green", "md": "tab:blue",
          "musel-no-sigma": "tab:orange", "musel-no-lp": "tab:purple", "musel-no-md": "tab:cyan",
          "gsy": "tab:olive", "igs": "tab:brown", "lcmd": "tab:pink", "bait": "gold", "maxdet": "darkgreen",
          "kmeanspp": "navy", "ivr": "crimson", "epig": "darkviolet"}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path, rows: Sequence[dict], columns: Sequence[str]) -> Path:
    """The figure as path (PNG) and its numbers as the CSV beside it; returns the PNG's path."""
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    _pyplot().close(fig)
    write_csv(path.with_suffix(".csv"), rows, columns)
    return path


def _rmse_panel(study_dir: Path, summary: list[dict], task: str, strategies: Sequence[str], stem: str, title: str,
                out) -> Path | None:
    labels = list(dict.fromkeys(r["strategy"] for r in summary if r["task"] == task))
    # Each strategy of the panel with its variants (strategy@settings, docs/READINGS.md) beside it.
    present = [label for s in strategies for label in labels if parse_label(label)[0] == s]
    missing = [s for s in strategies if not any(parse_label(label)[0] == s for label in present)]
    if not present:
        out(f"figures: {stem} skipped: no {task} runs of {', '.join(strategies)}")
        return None
    if missing:
        out(f"figures: {stem}: {', '.join(missing)} missing on {task}, plotted without")
    plt = _pyplot()
    unit = next(r.get("unit", METRE) for r in summary if r["task"] == task)
    scale, label = display(unit)               # metres drawn in mm, as the paper; a mixed-unit task normalised
    mean, sem_column = ("rmse_mean_mm", "rmse_sem_mm") if unit == METRE else ("rmse_mean", "rmse_sem")
    rows = [dict(r, **{mean: scale * r["rmse_mean"], sem_column: scale * r["rmse_sem"]})
            for s in present for r in summary if r["task"] == task and r["strategy"] == s]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for s in present:
        mine = [r for r in rows if r["strategy"] == s]
        n = max(r["n_seeds"] for r in mine)
        sem = np.nan_to_num([r[sem_column] for r in mine])
        base, settings = parse_label(s)
        variant = [label for label in present if parse_label(label)[0] == base].index(s)  # 0: the plain strategy
        ax.errorbar([r["iteration"] for r in mine], [r[mean] for r in mine], yerr=sem, label=f"{s} (n={n})",
                    color=COLORS.get(base), ls=VARIANT_STYLES[variant % len(VARIANT_STYLES)],
                    marker=VARIANT_MARKERS[variant % len(VARIANT_MARKERS)], ms=2.5, lw=1.2, capsize=2, elinewidth=0.8)
    ax.set_xlabel("iteration")
    ax.set_ylabel(f"test {label} (mean ± SEM over seeds)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = study_dir / FIGURES_DIR / f"{stem}.png"
    fig.savefig(path, dpi=130)
    plt.close(fig)
    write_csv(path.with_suffix(".csv"), rows, ("task", "strategy", "iteration", "n_seeds", mean, sem_column,
                                               *(("unit",) if unit != METRE else ())))
    return path


def _histogram_figure(study_dir: Path, runs: Sequence[RunInfo], out) -> Path | None:
    task, stem = "one_sphere", "sampling_histogram_one_sphere"
    groups = {s: [r for r in runs if r.task == task and r.strategy == s] for s in HISTOGRAM_STRATEGIES}
    missing = [s for s, g in groups.items() if not g]
    if missing:
        out(f"figures: {stem} skipped: no {task} runs of {', '.join(missing)}")
        return None
    from matplotlib.colors import LogNorm

    plt = _pyplot()
    space = groups[HISTOGRAM_STRATEGIES[0]][0].world_config().task_space()
    histograms = {s: sampling_histogram(g) for s, g in groups.items()}
    positive = np.concatenate([h[0][h[0] > 0] for h in histograms.values()])
    norm = LogNorm(vmin=positive.min(), vmax=positive.max())
    cmap = plt.get_cmap("viridis").with_extremes(bad="black")
    x0, x1, y0, y1 = space.region.bounds
    fig, axes = plt.subplots(1, len(groups), figsize=(5.2 * len(groups), 5.0), squeeze=False, sharey=True,
                             layout="constrained")  # constrained: no panel's labels over its neighbour's
    axes[0][0].set_ylabel("pos_y [m]")
    rows = []
    for ax, (s, (h, xe, ye)) in zip(axes[0], histograms.items()):
        image = ax.pcolormesh(xe, ye, np.ma.masked_equal(h, 0).T, norm=norm, cmap=cmap, shading="flat")
        for x in np.linspace(x0, x1, LP_BINS_PER_AXIS + 1):
            ax.axvline(x, color="white", lw=0.8)
        for y in np.linspace(y0, y1, LP_BINS_PER_AXIS + 1):
            ax.axhline(y, color="white", lw=0.8)
        polygon = np.vstack([space.region.polygon, space.region.polygon[:1]])
        ax.plot(polygon[:, 0], polygon[:, 1], color="tab:red", lw=1.0, ls="--")
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_xlabel("pos_x [m]")
        ax.set_title(f"{s}: {len(groups[s])} seeds, iterations >= 1", fontsize=10)
        for i in range(len(xe) - 1):
            for j in range(len(ye) - 1):
                rows.append({"strategy": s, "x_low": xe[i], "x_high": xe[i + 1], "y_low": ye[j], "y_high": ye[j + 1],
                             "fraction": h[i, j]})
    fig.colorbar(image, ax=axes[0].tolist(), shrink=0.8, label="share of selected samples (log)")
    fig.suptitle(f"{task}: sampling histogram {HISTOGRAM_BINS}x{HISTOGRAM_BINS}; white: LP regions "
                 f"({LP_BINS_PER_AXIS} per axis); red dashed: allowed region", fontsize=9)
    path = study_dir / FIGURES_DIR / f"{stem}.png"
    fig.savefig(path, dpi=130)
    plt.close(fig)
    write_csv(path.with_suffix(".csv"), rows, ("strategy", "x_low", "x_high", "y_low", "y_high", "fraction"))
    return path


def _boundary_figure(study_dir: Path, runs: Sequence[RunInfo], out, band: float = BOUNDARY_BAND_M,
                     strategies: Sequence[str] = BOUNDARY_STRATEGIES, stem: str = "boundary_counts",
                     pairs: Sequence[tuple[str, str]] = BOUNDARY_PAIRS,
                     paired_name: str = "boundary_paired.csv") -> Path | None:
    """Table 1: samples in the boundary band per checkpoint (random, md, musel), or the same for the field."""
    per_seed = boundary_counts_per_seed(runs, strategies=strategies, band=band)
    rows = boundary_counts(runs, band=band, per_seed=per_seed)
    if not rows:
        out(f"figures: {stem} skipped: no runs of {', '.join(strategies)}")
        return None
    plt = _pyplot()
    tasks = [t for t in TASKS if any(r["task"] == t for r in rows)]
    fig, axes = plt.subplots(1, len(tasks), figsize=(6.0 * len(tasks), 4.0), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        mine = [r for r in rows if r["task"] == task]
        checkpoints = sorted({r["iteration"] for r in mine})
        drawn = [s for s in strategies if any(r["strategy"] == s for r in mine)]
        width = 0.8 / len(drawn)
        x = np.arange(len(checkpoints))
        for j, s in enumerate(drawn):
            by = {r["iteration"]: r for r in mine if r["strategy"] == s}
            missing = {"count_mean": math.nan, "count_sem": math.nan}
            ax.bar(x + (j - (len(drawn) - 1) / 2) * width,
                   [by.get(c, missing)["count_mean"] for c in checkpoints], width,
                   yerr=np.nan_to_num([by.get(c, missing)["count_sem"] for c in checkpoints]), capsize=2,
                   color=COLORS.get(s), label=f"{s} (n={max(r['n_seeds'] for r in by.values())})")
        uniform = {r["iteration"]: r["uniform_expected"] for r in mine}
        ax.plot(x, [uniform[c] for c in checkpoints], "k_", ms=18, mew=1.5, label="uniform expectation")
        ax.set_xticks(x, [str(c) for c in checkpoints])
        ax.set_xlabel("iteration")
        ax.set_ylabel(f"selected samples within {1e3 * band:.0f} mm of the region edge")
        ax.set_title(task, fontsize=10)
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=8)
    fig.tight_layout()
    path = study_dir / FIGURES_DIR / f"{stem}.png"
    fig.savefig(path, dpi=130)
    plt.close(fig)
    write_csv(path.with_suffix(".csv"), rows, BOUNDARY_COLUMNS)
    write_csv(path.with_name(paired_name), boundary_paired(per_seed, pairs), BOUNDARY_PAIRED_COLUMNS)
    return path


def _lp_figures(study_dir: Path, runs: Sequence[RunInfo], out) -> list[Path | None]:
    """Fig. 2 for the lp strategy, and one more for each of its variants (another LP reading): the profiles of
    the readings side by side."""
    task = "one_sphere"
    labels = sorted({r.strategy for r in runs if r.task == task and parse_label(r.strategy)[0] == LP_PROFILE_STRATEGY})
    if not labels:
        out(f"figures: lp_profiles_one_sphere skipped: no {task} runs of {LP_PROFILE_STRATEGY}")
        return [None]
    return [_lp_figure(study_dir, [r for r in runs if r.task == task and r.strategy == label], task, label, out)
            for label in labels]


def _lp_figure(study_dir: Path, group: Sequence[RunInfo], task: str, strategy: str, out) -> Path | None:
    settings = "_".join(setting.replace("=", "-") for setting in parse_label(strategy)[1])
    stem = f"lp_profiles_{task}" + (f"_{settings}" if settings else "")
    rows = lp_profiles(group)
    if not rows:
        out(f"figures: {stem} skipped: the {strategy} runs logged no LP snapshots")
        return None
    plt = _pyplot()
    space = group[0].world_config().task_space()
    fig, axes = plt.subplots(1, 2, figsize=(12.0, 4.4))
    seeds = sorted({r["seed"] for r in rows})
    for color, (name, region) in zip(("tab:blue", "tab:orange", "tab:green", "tab:red"), LP_PROFILE_REGIONS.items()):
        b = lp_region_bounds(space, region)
        label = (f"{name} {region}: alpha [{math.degrees(b[0, 0]):.1f}, {math.degrees(b[0, 1]):.1f}] deg, "
                 f"x [{b[1, 0]:.3f}, {b[1, 1]:.3f}), y [{b[2, 0]:.3f}, {b[2, 1]:.3f}) m")
        series = {}
        for seed in seeds:
            mine = [r for r in rows if r["region"] == name and r["seed"] == seed]
            series[seed] = {r["iteration"]: r["learning_progress"] for r in mine}
        common = sorted(set.intersection(*(set(v) for v in series.values())))
        for ax in axes:
            for values in series.values():
                ax.plot(list(values), list(values.values()), color=color, lw=0.6, alpha=0.45)
            ax.plot(common, [np.mean([v[i] for v in series.values()]) for i in common], color=color, lw=2.0,
                    label=label)
    axes[1].set_yscale("log")
    for ax, scale in zip(axes, ("linear", "log")):
        ax.set_xlabel("iteration (training round of the snapshot)")
        ax.set_ylabel(f"learning progress LP ({scale} scale)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"{task}, strategy {strategy}: LP of two regions, thin lines one per seed "
                 f"({len(group)}), thick their mean", fontsize=9)
    return _save(fig, study_dir / FIGURES_DIR / f"{stem}.png", rows, LP_PROFILE_COLUMNS)


CALIBRATION_COLUMNS = ("task", "strategy", "iteration", "n_seeds", "within_1_sigma_mean", "within_2_sigma_mean",
                       "nll_mean", "sigma_error_spearman_mean")
NOMINAL_COVERAGE = {1: 0.6827, 2: 0.9545}  # a calibrated Gaussian's share within 1 and 2 std


def _calibration_figure(study_dir: Path, summary: list[dict], out) -> Path | None:
    """Uncertainty quality per checkpoint: coverage of 1 and 2 predictive std, and sigma's rank correlation with
    the error (musel_ros.run.evaluation), mean over seeds."""
    stem = "uncertainty_quality"
    rows = [r for r in summary if math.isfinite(r.get("within_1_sigma_mean", math.nan))]
    if not rows:
        out(f"figures: {stem} skipped: the runs recorded no uncertainty quality (made before it was measured)")
        return None
    plt = _pyplot()
    tasks = sorted(dict.fromkeys(r["task"] for r in rows), key=lambda t: TASKS.index(t) if t in TASKS else len(TASKS))
    fig, axes = plt.subplots(2, len(tasks), figsize=(6.0 * len(tasks), 7.0), squeeze=False)
    for column, task in enumerate(tasks):
        mine = [r for r in rows if r["task"] == task]
        for strategy in dict.fromkeys(r["strategy"] for r in mine):
            series = [r for r in mine if r["strategy"] == strategy]
            iterations = [r["iteration"] for r in series]
            color = COLORS.get(strategy)
            axes[0][column].plot(iterations, [r["within_1_sigma_mean"] for r in series], color=color, label=strategy)
            axes[0][column].plot(iterations, [r["within_2_sigma_mean"] for r in series], color=color, ls="--")
            axes[1][column].plot(iterations, [r["sigma_error_spearman_mean"] for r in series], color=color,
                                 label=strategy)
        for k, share in NOMINAL_COVERAGE.items():
            axes[0][column].axhline(share, color="k", lw=0.8, ls=":" if k == 1 else "-.")
        axes[0][column].set_title(f"{task}: errors within 1 std (solid) and 2 std (dashed); calibrated: dotted",
                                  fontsize=9)
        axes[0][column].set_ylabel("share of test errors")
        axes[1][column].set_ylabel("Spearman(sigma, |error|)")
        axes[1][column].set_xlabel("iteration")
        for ax in axes[:, column]:
            ax.grid(alpha=0.3)
        axes[0][column].legend(fontsize=7)
    return _save(fig, study_dir / FIGURES_DIR / f"{stem}.png", rows, CALIBRATION_COLUMNS)


def _effects_figure(study_dir: Path, runs: Sequence[RunInfo], task: str, out) -> Path | None:
    """Each effect dimension's test RMSE (its own unit, metres as mm) per strategy: one panel per effect."""
    rows = effect_rows([run for run in runs if run.task == task])
    effects = list(dict.fromkeys((r["effect"], r["unit"]) for r in rows))
    plt = _pyplot()
    fig, axes = plt.subplots(1, len(effects), figsize=(4.2 * len(effects), 3.6), squeeze=False)
    for ax, (effect, unit) in zip(axes[0], effects):
        scale, label = display(unit)
        for strategy in dict.fromkeys(r["strategy"] for r in rows):
            mine = [r for r in rows if r["effect"] == effect and r["strategy"] == strategy]
            ax.errorbar([r["iteration"] for r in mine], [scale * r["rmse_mean"] for r in mine],
                        yerr=np.nan_to_num([scale * r["rmse_sem"] for r in mine]), label=strategy,
                        color=COLORS.get(parse_label(strategy)[0]), marker="o", ms=2.5, lw=1.2, capsize=2)
        ax.set_title(effect, fontsize=10)
        ax.set_xlabel("iteration")
        ax.set_ylabel(f"test {label}")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"{task}: each effect's test RMSE (mean ± SEM over seeds)", fontsize=10)
    return _save(fig, study_dir / FIGURES_DIR / f"rmse_{safe_name(task)}_effects.png", rows, EFFECTS_COLUMNS)


def make_figures(study_dir: Path, out: Callable[[str], None] = print, band: float = BOUNDARY_BAND_M) -> list[Path]:
    """Every figure the study's runs allow, into <study>/figures/ (PNG + CSV each); returns the PNG paths.

    band: width [m] of the boundary band of the boundary counts."""
    if not band > 0:
        raise StudyError(f"the boundary band must be positive, got {band}")
    study_dir = require_study(study_dir)
    runs = completed_runs(study_dir, out, "figures")
    (study_dir / FIGURES_DIR).mkdir(parents=True, exist_ok=True)
    summary, _ = summarize(runs)
    logged = [r for r in runs if RunFolder(r.path).has_log()]  # a record (musel_ros.study.records) has no log
    pushed = [r for r in logged if r.task in TASKS]  # the figures of pushes (positions, walls) draw these
    own = list(dict.fromkeys(r.task for r in runs if r.task not in TASKS))  # tasks of your own
    if len(logged) < len(runs):
        out(f"figures: {len(runs) - len(logged)} runs are records without a log; the figures from logs draw the "
            f"other {len(logged)}")
    made = [
        _rmse_panel(study_dir, summary, "one_sphere", SINGLE_MEASURE, "rmse_one_sphere_single",
                    "one sphere: single-measure strategies vs MUSEL (Fig. 3 left)", out),
        _rmse_panel(study_dir, summary, "one_sphere", ABLATIONS, "rmse_one_sphere_ablations",
                    "one sphere: MUSEL ablations (Fig. 3 right)", out),
        _rmse_panel(study_dir, summary, "two_sphere", TWO_SPHERE_COMPARISON, "rmse_two_sphere",
                    "two spheres: MUSEL vs MD and random (Fig. 5)", out),
        _rmse_panel(study_dir, summary, "box", TWO_SPHERE_COMPARISON, "rmse_box",
                    "box, 4 inputs, 3 effects (beyond the paper): MUSEL vs MD and random", out),
        *(_rmse_panel(study_dir, summary, task, FIELD, f"rmse_{task}_field",
                      f"{task}: MUSEL against the field (docs/FIELD.md)", out)
          for task in TASKS if any(r["task"] == task and parse_label(r["strategy"])[0] in PEER_STRATEGIES
                                   for r in summary)),
        *(panel for task in own for panel in (
            _rmse_panel(study_dir, summary, task, [s for s in STRATEGIES if any(
                r["task"] == task and parse_label(r["strategy"])[0] == s for r in summary)], f"rmse_{safe_name(task)}",
                        f"{task}: test RMSE of each strategy", out),
            _effects_figure(study_dir, runs, task, out))),
        _histogram_figure(study_dir, pushed, out),
        _boundary_figure(study_dir, pushed, out, band),
        *([_boundary_figure(study_dir, pushed, out, band, FIELD, "boundary_counts_field", FIELD_BOUNDARY_PAIRS,
                            "boundary_field_paired.csv")]
          if any(r.strategy in PEER_STRATEGIES for r in pushed) else []),  # the peers as published, no variant
        *_lp_figures(study_dir, pushed, out),
        _calibration_figure(study_dir, summary, out),
    ]
    made = [p for p in made if p is not None]
    out(f"figures: {len(made)} figures in {study_dir / FIGURES_DIR}: {', '.join(p.name for p in made)}")
    return made
