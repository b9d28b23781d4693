"""Where each strategy stands against MUSEL on each task: the leaderboard of a study (docs/FIELD.md).

Per task, the strategies ranked by RMSE-AUC (lower is better), each with its AUC, its RMSE at MILESTONE iterations
(where the runs went past it) and its final RMSE (mean ± SEM over seeds), and its difference from MUSEL paired by
seed (strategy − musel: positive means worse than MUSEL) with the bootstrap 95 % CI, the paired t-test and
Wilcoxon p-values of musel_ros.study.paired, and the t-test p-value adjusted for the comparisons with MUSEL on that
task and measure (Holm 1979, "A simple sequentially rejective multiple test procedure", Scand. J. Statist. 6:
step-down, family-wise error rate). Written as leaderboard.csv and leaderboard.md by the study's aggregate step
when a task has MUSEL and at least one other strategy.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

from musel_ros.study.tables import write_csv
from musel_ros.task.units import METRE, NORMALISED, display

LEADERBOARD_CSV, LEADERBOARD_MD = "leaderboard.csv", "leaderboard.md"
REFERENCE = "musel"
MILESTONE = 1000   # the budget of the quick and box presets: how far a strategy is at a third of the paper's 3000
MEASURES = ("auc", "milestone", "final")  # RMSE-AUC, the RMSE at MILESTONE and at the last common checkpoint
LEADERBOARD_COLUMNS = ("task", "rank", "strategy", "n_seeds", "auc_mean", "auc_sem", "milestone_iteration",
                       "milestone_rmse_mean", "milestone_rmse_sem", "final_iteration", "final_rmse_mean",
                       "final_rmse_sem", *(f"{m}_{c}" for m in MEASURES for c in (
                           "diff", "ci_low", "ci_high", "ttest_p", "wilcoxon_p", "holm_p")), "unit")


def holm(p_values: Sequence[float]) -> list[float]:
    """Holm's step-down adjusted p-values, in the order given (NaN stays NaN and does not count in the family)."""
    finite = sorted((p, i) for i, p in enumerate(p_values) if not math.isnan(p))
    adjusted, running = [math.nan] * len(p_values), 0.0
    for rank, (p, i) in enumerate(finite):
        running = max(running, min(1.0, (len(finite) - rank) * p))
        adjusted[i] = running
    return adjusted


def _versus_reference(paired: Sequence[dict], task: str, strategy: str, measure: str) -> dict | None:
    """The paired row of strategy against the reference, oriented as strategy − reference."""
    for row in paired:
        if row["task"] != task or row["measure"] != measure:
            continue
        if (row["a"], row["b"]) == (strategy, REFERENCE):
            return dict(row)
        if (row["a"], row["b"]) == (REFERENCE, strategy):
            return {**row, "mean_diff": -row["mean_diff"], "ci_low": -row["ci_high"], "ci_high": -row["ci_low"]}
    return None


def leaderboard_rows(summary: Sequence[dict], aucs: Sequence[dict], paired: Sequence[dict]) -> list[dict]:
    """LEADERBOARD_COLUMNS rows of every task that has the reference and another strategy."""
    rows = []
    for task in dict.fromkeys(a["task"] for a in aucs):
        board = sorted((a for a in aucs if a["task"] == task), key=lambda a: a["auc_mean"])
        if REFERENCE not in {a["strategy"] for a in board} or len(board) < 2:
            continue
        evaluations = {a["strategy"]: {r["iteration"]: r for r in summary
                                       if r["task"] == task and r["strategy"] == a["strategy"]} for a in board}
        final = min(max(at) for at in evaluations.values())
        milestone = MILESTONE if MILESTONE < final and all(MILESTONE in at for at in evaluations.values()) else None
        task_rows = []
        for rank, entry in enumerate(board, start=1):
            at = evaluations[entry["strategy"]]
            row = {"task": task, "rank": rank, "strategy": entry["strategy"], "n_seeds": entry["n_seeds"],
                   "auc_mean": entry["auc_mean"], "auc_sem": entry["auc_sem"], "milestone_iteration": milestone,
                   "milestone_rmse_mean": at[milestone]["rmse_mean"] if milestone else math.nan,
                   "milestone_rmse_sem": at[milestone]["rmse_sem"] if milestone else math.nan,
                   "final_iteration": final, "final_rmse_mean": at[final]["rmse_mean"],
                   "final_rmse_sem": at[final]["rmse_sem"], "unit": entry.get("unit", METRE)}
            for measure, key in (("auc", "auc"), ("milestone", f"rmse@{milestone}"), ("final", f"rmse@{final}")):
                versus = _versus_reference(paired, task, entry["strategy"], key) or {}
                row.update({f"{measure}_diff": versus.get("mean_diff", math.nan),
                            f"{measure}_ci_low": versus.get("ci_low", math.nan),
                            f"{measure}_ci_high": versus.get("ci_high", math.nan),
                            f"{measure}_ttest_p": versus.get("ttest_p", math.nan),
                            f"{measure}_wilcoxon_p": versus.get("wilcoxon_p", math.nan)})
            task_rows.append(row)
        for measure in MEASURES:
            for row, p in zip(task_rows, holm([r[f"{measure}_ttest_p"] for r in task_rows])):
                row[f"{measure}_holm_p"] = p
        rows.extend(task_rows)
    return rows


def _pm(mean: float, sem: float, scale: float = 1.0, digits: str = "2f") -> str:
    return f"{scale * mean:.{digits}}" + ("" if math.isnan(sem) else f" ± {scale * sem:.{digits}}")


def _p(p: float) -> str:
    return "" if math.isnan(p) else (f"{p:.3f}" if p >= 0.001 else f"{p:.1e}")


def _difference(r: dict, measure: str, scale: float = 1.0, digits: str = "2f") -> str:
    if r["strategy"] == REFERENCE:
        return "—"
    return (f"{scale * r[f'{measure}_diff']:+.{digits}} [{scale * r[f'{measure}_ci_low']:+.{digits}}, "
            f"{scale * r[f'{measure}_ci_high']:+.{digits}}]")


def leaderboard_markdown(rows: Sequence[dict]) -> str:
    """One table per task: rank, strategy, AUC, the RMSE at the milestone (where there is one) and at the end, and
    the paired differences from MUSEL."""
    lines = []
    for task in dict.fromkeys(r["task"] for r in rows):
        mine = [r for r in rows if r["task"] == task]
        final, milestone, unit = mine[0]["final_iteration"], mine[0]["milestone_iteration"], mine[0].get("unit", METRE)
        scale, label = display(unit)  # metres shown as mm; the normalised RMSE has no unit
        digits = "2f" if unit == METRE else "4g"
        what, shown = label.partition(" [")[0], label.partition("[")[2].rstrip("]")
        end = f" [{shown}]" if shown else ""
        area = "[x iterations]" if unit == NORMALISED else f"[{unit} x iterations]"
        at = f"at iterations {milestone} and {final}" if milestone else f"at iteration {final}"
        measures = (["milestone"] if milestone else []) + ["final"]
        names = {"milestone": f"RMSE@{milestone}", "final": "RMSE@end"}
        lines += [f"### {task}", "",
                  f"{what}-AUC {area} and {what} {at}{end}, mean ± SEM over seeds; "
                  "Δ = strategy − musel paired by seed (positive: worse than MUSEL), bootstrap 95 % CI, paired "
                  "t-test p, Wilcoxon p, Holm-adjusted t p over the comparisons with MUSEL on this task.", "",
                  "| rank | strategy | n | AUC | Δ AUC [95 % CI] | t p | W p | Holm p | " + " | ".join(
                      f"{names[m]}{end} | Δ {names[m]}{end} [95 % CI] | t p | Holm p" for m in measures) + " |",
                  "|---" * (8 + 4 * len(measures)) + "|"]
        for r in mine:
            cells = [str(r["rank"]), r["strategy"], str(r["n_seeds"]), _pm(r["auc_mean"], r["auc_sem"]),
                     _difference(r, "auc"), _p(r["auc_ttest_p"]), _p(r["auc_wilcoxon_p"]), _p(r["auc_holm_p"])]
            for m in measures:
                cells += [_pm(r[f"{m}_rmse_mean"], r[f"{m}_rmse_sem"], scale, digits),
                          _difference(r, m, scale, digits), _p(r[f"{m}_ttest_p"]), _p(r[f"{m}_holm_p"])]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def write_leaderboard(study_dir: Path, summary: Sequence[dict], aucs: Sequence[dict],
                      paired: Sequence[dict]) -> list[Path]:
    """leaderboard.csv and leaderboard.md of a study (none when no task has MUSEL and another strategy)."""
    rows = leaderboard_rows(summary, aucs, paired)
    if not rows:
        return []
    md = Path(study_dir) / LEADERBOARD_MD
    md.write_text(leaderboard_markdown(rows))
    return [write_csv(Path(study_dir) / LEADERBOARD_CSV, rows, LEADERBOARD_COLUMNS), md]
