"""Measure the stopping rules (musel_ros/run/stopping.py) against the oracle stop, on finished runs with a test grid.

A rule decides from the evaluations so far alone, so applied to a finished run's metrics.csv it stops where it would
have stopped the run. The oracle stop is the first evaluation whose test-grid RMSE has come within 5 % of the
run's final one. For every rule and parameter pair this writes, per task and over all tasks: the iterations early
(< 0) or late (> 0) against the oracle (median and mean absolute, as a share of the run's iterations), the share of
runs whose RMSE at the stop is within 5 % of the final, and the RMSE left at the stop (its excess over the final).
A rule that never fires stops at the run's end.

    python scripts/tools/stopping_rules.py RUNS_DIR... [--out results/stopping_rules.json]

RUNS_DIR: folders of run folders (runs with --holdout for holdout_plateau). Prints the table (markdown) of each
rule's best parameters (the least mean |stop - oracle|, then the least RMSE left); the JSON holds every pair and
every run's stop, and the figure beside it (.png) each task's RMSE over its final one with the oracle's and each
rule's median stop.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from musel_ros.run.folder import COMPLETED, RunFolder
from musel_ros.run.stopping import RULES, StopRule
from musel_ros.task import TaskSpace
from musel_ros.task.units import measure_unit, NORMALISED

ORACLE_MARGIN = 0.05  # the oracle stop: the RMSE within this share of the run's final one
PARAMETERS = {  # (window, threshold) pairs tried per rule: each rule's defaults and a spread around them
    "holdout_plateau": [(w, t) for w in (2, 3, 5, 8) for t in (0.01, 0.02, 0.05, 0.1, 0.2)],
    "prequential_plateau": [(w, t) for w in (3, 5, 8, 12) for t in (0.02, 0.05, 0.1, 0.2, 0.3)],
    "max_sigma": [(w, t) for w in (1, 3) for t in (0.3, 0.5, 0.7, 0.9)],
    "stable_predictions": [(w, t) for w in (2, 3, 5) for t in (0.02, 0.05, 0.1, 0.2)],
}


def runs_of(dirs: list[Path]) -> list[tuple[str, list]]:
    """(task name, evaluations) of every completed run with a test grid under dirs."""
    found = []
    for runs_dir in dirs:
        for path in sorted(p for p in runs_dir.iterdir() if p.is_dir()):
            folder = RunFolder(path)
            if folder.status() != COMPLETED:
                continue
            record, evaluations = folder.config(), folder.evaluations()
            if record.get("measure", "grid") != "grid" or len(evaluations) < 2:
                continue
            space = TaskSpace.from_description(record["task_space"])
            units_free = measure_unit(space) == NORMALISED
            found.append((record["task_name"], evaluations, units_free))
    return found


def figure(evaluation, units_free: bool) -> float:
    return evaluation.nrmse if units_free else evaluation.rmse


def judge(rule: StopRule, evaluations: list, units_free: bool) -> dict:
    """One run's stop under the rule against its oracle stop."""
    values = np.array([figure(e, units_free) for e in evaluations])
    iterations = [e.iteration for e in evaluations]
    final = values[-1]
    oracle = iterations[int(np.argmax(values <= (1 + ORACLE_MARGIN) * final))]
    stop = rule.stop_at(evaluations)
    stop = iterations[-1] if stop is None else stop
    at_stop = values[iterations.index(stop)]
    return {"stop": stop, "oracle": oracle, "n_iter": iterations[-1], "off": stop - oracle,
            "rmse_left": float(at_stop / final - 1), "within": bool(at_stop <= (1 + ORACLE_MARGIN) * final)}


def summary(judged: list[dict]) -> dict:
    off = np.array([j["off"] / j["n_iter"] for j in judged])
    return {"runs": len(judged), "median_off": float(np.median(off)), "mean_abs_off": float(np.mean(np.abs(off))),
            "early": float(np.mean(off < 0)), "within_5pct": float(np.mean([j["within"] for j in judged])),
            "rmse_left_median": float(np.median([j["rmse_left"] for j in judged])),
            "rmse_left_max": float(np.max([j["rmse_left"] for j in judged])),
            "saved": float(np.mean([1 - j["stop"] / j["n_iter"] for j in judged]))}


def compare(ranked: list, tasks: list[str]) -> list[dict]:
    """The best rule (at its best parameters) against each other rule at its best, paired by run: the Wilcoxon
    signed-rank test of |stop - oracle| (a share of n_iter) and of the RMSE left (scipy.stats)."""
    from scipy.stats import wilcoxon

    def per_run(row, key):
        return np.array([key(j) for task in tasks for j in row["runs"][task]])

    first = ranked[0][1]
    out = []
    for _, row in ranked[1:]:
        entry = {"best": first["rule"], "other": row["rule"], "runs": int(len(per_run(first, lambda j: 0)))}
        for name, key in (("abs_off", lambda j: abs(j["off"]) / j["n_iter"]), ("rmse_left", lambda j: j["rmse_left"])):
            a, b = per_run(first, key), per_run(row, key)
            entry[f"{name}_mean_difference"] = float(np.mean(a - b))
            entry[f"{name}_wilcoxon_p"] = float(wilcoxon(a, b).pvalue) if np.any(a != b) else 1.0
        out.append(entry)
    return out


def plot(runs: list, tasks: list[str], best: list[dict], path: Path) -> None:
    """Per task: every run's RMSE over its final one (thin), their median, and the median stop of the oracle and of
    each rule at its best parameters."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(tasks), figsize=(4.5 * len(tasks), 3.6), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        curves = [(np.array([e.iteration for e in ev]), np.array([figure(e, free) for e in ev]))
                  for t, ev, free in runs if t == task]
        for x, y in curves:
            ax.plot(x, y / y[-1], color="0.8", lw=0.6)
        x = curves[0][0]
        ax.plot(x, np.median([y / y[-1] for _, y in curves if len(y) == len(x)], axis=0), color="k", lw=1.5,
                label="median run")
        ax.axvline(np.median([j["oracle"] for j in best[0]["runs"][task]]), color="k", ls="--", label="oracle")
        for i, row in enumerate(best):  # line styles of their own: rules often stop at the same median
            ax.axvline(np.median([j["stop"] for j in row["runs"][task]]), color=f"C{i}", lw=2.5 - 0.5 * i,
                       ls=("-", "-.", ":", (0, (5, 2)))[i % 4],
                       label=f"{row['rule']} ({row['window']}, {row['threshold']:g})")
        ax.set(title=task, xlabel="iteration", ylabel="RMSE / final RMSE", yscale="log")
    axes[0][-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs_dirs", nargs="+", type=Path)
    parser.add_argument("--out", type=Path, default=Path("results/stopping_rules.json"))
    args = parser.parse_args(argv)
    runs = runs_of(args.runs_dirs)
    if not runs:
        print("stopping_rules: no completed run with a test grid there", file=sys.stderr)
        return 1
    tasks = sorted({task for task, _, _ in runs})
    table = []
    for name, pairs in PARAMETERS.items():
        for window, threshold in pairs:
            if RULES[name].needs_holdout and not any(np.isfinite(e.holdout_rmse) for _, ev, _ in runs for e in ev):
                continue
            rule = StopRule(name, window, threshold)
            judged = {task: [judge(rule, ev, free) for t, ev, free in runs if t == task] for task in tasks}
            every = [j for js in judged.values() for j in js]
            table.append({"rule": name, "window": window, "threshold": threshold, "all": summary(every),
                          "tasks": {task: summary(js) for task, js in judged.items()},
                          "runs": {task: js for task, js in judged.items()}})
    best = {}
    for row in table:  # each rule's best parameters: the least mean |iterations off|, then the least RMSE left
        key = (row["all"]["mean_abs_off"], row["all"]["rmse_left_median"])
        if row["rule"] not in best or key < best[row["rule"]][0]:
            best[row["rule"]] = (key, row)
    paired = compare(sorted(best.values(), key=lambda b: b[0]), tasks)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"oracle_margin": ORACLE_MARGIN, "tasks": tasks,
                                    "runs_per_task": {t: sum(1 for r in runs if r[0] == t) for t in tasks},
                                    "defaults": {n: {"window": k.window, "threshold": k.threshold}
                                                 for n, k in RULES.items()},
                                    "best": {n: {"window": r["window"], "threshold": r["threshold"]}
                                             for n, (_, r) in best.items()},
                                    "paired": paired,
                                    "table": table}, indent=1))
    print("| rule | window | threshold | task | runs | stop - oracle (median, share of n_iter) | mean abs | early "
          "| RMSE within 5 % at stop | RMSE left (median, max) | iterations saved |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for _, row in sorted(best.values(), key=lambda b: b[0]):
        for task, s in [*row["tasks"].items(), ("all", row["all"])]:
            print(f"| {row['rule']} | {row['window']} | {row['threshold']:g} | {task} | {s['runs']} | "
                  f"{100 * s['median_off']:+.0f} % | {100 * s['mean_abs_off']:.0f} % | {100 * s['early']:.0f} % | "
                  f"{100 * s['within_5pct']:.0f} % | {100 * s['rmse_left_median']:+.1f} %, "
                  f"{100 * s['rmse_left_max']:+.1f} % | {100 * s['saved']:.0f} % |")
    plot(runs, tasks, [row for _, row in best.values()], args.out.with_suffix(".png"))
    for entry in paired:
        print(f"{entry['best']} vs {entry['other']} over {entry['runs']} runs: |stop - oracle| "
              f"{100 * entry['abs_off_mean_difference']:+.1f} % of n_iter (Wilcoxon p = {entry['abs_off_wilcoxon_p']:.2g}), "
              f"RMSE left {100 * entry['rmse_left_mean_difference']:+.1f} % (p = {entry['rmse_left_wilcoxon_p']:.2g})")
    print(f"stopping_rules: {len(runs)} runs of {', '.join(tasks)}; every pair in {args.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
