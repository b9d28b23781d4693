"""The study's leaderboard: Holm's adjustment against a hand-worked case, the ranking and the orientation of every
paired difference as strategy − musel, whichever way round paired.csv holds the pair."""
import math

import pytest

from musel_ros.study.leaderboard import holm, leaderboard_markdown, leaderboard_rows


def test_holm_by_hand():
    # sorted: 0.005 x 4 = 0.02, 0.01 x 3 = 0.03, 0.03 x 2 = 0.06, 0.04 x 1 = 0.04 -> 0.06 (never below the previous)
    assert holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    assert holm([0.5, 0.9]) == [1.0, 1.0]  # capped at 1
    adjusted = holm([0.02, math.nan, 0.04])  # NaN leaves the family: m = 2
    assert adjusted[0] == pytest.approx(0.04) and math.isnan(adjusted[1]) and adjusted[2] == pytest.approx(0.04)


def _paired(a, b, measure, diff, low, high, t):
    return {"task": "box", "a": a, "b": b, "measure": measure, "n_seeds": 5, "mean_diff": diff, "ci_low": low,
            "ci_high": high, "wilcoxon_p": 2 * t, "ttest_p": t}


def test_rows_rank_by_auc_and_orient_every_difference_against_musel():
    aucs = [{"task": "box", "strategy": s, "n_seeds": 5, "auc_mean": m, "auc_sem": 0.1}
            for s, m in (("random", 3.0), ("musel", 2.0), ("lcmd", 1.5))]
    summary = [{"task": "box", "strategy": s, "iteration": i, "rmse_mean": r, "rmse_sem": 0.001}
               for s, r in (("random", 0.03), ("musel", 0.02), ("lcmd", 0.019)) for i in (500, 1000)]
    paired = [  # musel comes first against random (as paired.csv orders the paper's strategies), last against lcmd
        _paired("musel", "random", "auc", -1.0, -1.4, -0.6, 0.01),
        _paired("musel", "random", "rmse@1000", -0.01, -0.012, -0.008, 0.02),
        _paired("lcmd", "musel", "auc", -0.5, -0.8, -0.2, 0.03),
        _paired("lcmd", "musel", "rmse@1000", -0.001, -0.002, 0.0005, 0.3),
        _paired("lcmd", "random", "auc", -1.5, -1.9, -1.1, 0.001),
    ]
    rows = leaderboard_rows(summary, aucs, paired)
    assert [(r["rank"], r["strategy"]) for r in rows] == [(1, "lcmd"), (2, "musel"), (3, "random")]
    lcmd, musel, random = rows
    assert (lcmd["auc_diff"], lcmd["auc_ci_low"], lcmd["auc_ci_high"]) == (-0.5, -0.8, -0.2)  # as stored
    assert (random["auc_diff"], random["auc_ci_low"], random["auc_ci_high"]) == (1.0, 0.6, 1.4)  # flipped
    assert random["final_diff"] == 0.01 and random["final_iteration"] == 1000
    assert math.isnan(musel["auc_diff"]) and math.isnan(musel["auc_holm_p"])
    assert lcmd["auc_holm_p"] == pytest.approx(0.03) and random["auc_holm_p"] == pytest.approx(0.02)  # m = 2
    table = leaderboard_markdown(rows)
    assert "| 3 | random | 5 | 3.00 ± 0.10 | +1.00 [+0.60, +1.40] | 0.010 |" in table
    assert "| 2 | musel |" in table


def test_no_board_without_musel_or_a_rival():
    aucs = [{"task": "box", "strategy": "md", "n_seeds": 5, "auc_mean": 2.0, "auc_sem": 0.1},
            {"task": "box", "strategy": "random", "n_seeds": 5, "auc_mean": 3.0, "auc_sem": 0.1}]
    assert leaderboard_rows([], aucs, []) == []


def test_runs_past_1000_iterations_also_show_the_rmse_at_1000_with_its_own_paired_difference():
    aucs = [{"task": "box", "strategy": s, "n_seeds": 5, "auc_mean": m, "auc_sem": 0.1}
            for s, m in (("random", 3.0), ("musel", 2.0))]
    summary = [{"task": "box", "strategy": s, "iteration": i, "rmse_mean": r * 1000 / i, "rmse_sem": 0.001}
               for s, r in (("random", 0.03), ("musel", 0.02)) for i in (500, 1000, 1500)]
    paired = [_paired("musel", "random", "auc", -1.0, -1.4, -0.6, 0.01),
              _paired("musel", "random", "rmse@1000", -0.01, -0.012, -0.008, 0.02),
              _paired("musel", "random", "rmse@1500", -0.004, -0.006, -0.002, 0.04)]
    musel, random = leaderboard_rows(summary, aucs, paired)
    assert (random["milestone_iteration"], random["final_iteration"]) == (1000, 1500)
    assert random["milestone_rmse_mean"] == 0.03 and random["milestone_diff"] == 0.01
    assert random["final_rmse_mean"] == 0.02 and random["final_diff"] == 0.004
    table = leaderboard_markdown([musel, random])
    assert "at iterations 1000 and 1500 [mm]" in table and "| RMSE@1000 [mm] | Δ RMSE@1000 [mm] [95 % CI] |" in table
    assert "| 2 | random | 5 | 3.00 ± 0.10 | +1.00 [+0.60, +1.40] | 0.010 | 0.020 | 0.010 | 30.00 ± 1.00 | " \
           "+10.00 [+8.00, +12.00] | 0.020 | 0.020 | 20.00 ± 1.00 | +4.00 [+2.00, +6.00] | 0.040 | 0.040 |" in table
