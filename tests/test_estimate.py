"""The study's time estimate (musel_ros.study.estimate) and its calibration's arithmetic (musel_ros.study.calibrate),
against hand-worked values."""
import dataclasses

import numpy as np
import pytest

from musel_ros.run.config import RunConfig
from musel_ros.study.calibrate import windows
from musel_ros.study.estimate import (Floor, GroupCost, estimate_study_s, group_cost, peer_select_cpu_s, price_at,
                                      prices_for_effects, shared_cores_s, study_floor, table_cost)

TABLE = {"5": {"100": 1.0, "300": 3.0}, "10": {"100": 2.0, "300": 5.0}}


@pytest.mark.parametrize("size, n, expected", [
    (5, 200, 2.0),      # between the measured n
    (10, 300, 5.0),     # a measured point
    (5, 1000, 3.0),     # held beyond the last n
    (7.5, 100, 1.5),    # between the measured R
    (20, 100, 4.0),     # beyond them, linear in R: 2 + 10 x (2 - 1) / 5
    (1, 100, 0.2),      # below them: 1 - 4 x 0.2
])
def test_a_cost_table_is_linear_in_n_and_in_the_group_size(size, n, expected):
    assert float(table_cost(TABLE, size, n)) == pytest.approx(expected)


def test_groups_that_would_use_more_cores_than_the_machine_has_share_them():
    a, b = GroupCost(alone_s=100.0, cpu_s=160.0), GroupCost(alone_s=50.0, cpu_s=80.0)
    # Side by side they would use 3.2 cores of 2: both go 1.6x slower; b ends at 80 s with a half done, which
    # then goes on alone at its own pace (50 s more).
    assert shared_cores_s([a, b], workers=2, cores=2) == pytest.approx(130.0)
    assert shared_cores_s([a, b], workers=1, cores=2) == pytest.approx(150.0)
    light = GroupCost(alone_s=100.0, cpu_s=90.0)  # under a core each: side by side at their own pace
    assert shared_cores_s([light, light], workers=2, cores=2) == pytest.approx(100.0)


def model(**changes):
    base = {"cores": 2, "start_s": 3.0, "efficiency": 1.0,
            "group_cpu_s": {"svdkl": {"10": {"1": 1.0, "5000": 1.0}}, "auto": {"10": {"1": 2.0, "5000": 2.0}}},
            "batched_cpu_s": {"svdkl": {"10": {"1": 0.4, "5000": 0.4}}, "auto": {"10": {"1": 1.0, "5000": 1.0}}},
            "execute_cpu_s": {"one_sphere": 0.1},
            "peer_select": {"svdkl": {"2": {"linear_s": {"lcmd": {"3000": 0.3}}, "fixed_s": {"ivr": {"3000": 0.01}}}}}}
    return {**base, **changes}


def test_a_push_groups_pushes_overlap_its_members_own_work_but_not_its_batched_computations():
    runs = [RunConfig(task="one_sphere", seed=s, n_iter=100) for s in range(10)]
    cost = group_cost(runs, model())
    # a round: batched 0.4 s, own 0.6 s, 10 pushes of 0.1 s: 0.4 + max(0.6, (0.6 + 1.0) / 2) = 1.2 s
    assert cost == GroupCost(alone_s=pytest.approx(3.0 + 100 * 1.2), cpu_s=pytest.approx(3.0 + 100 * 2.0),
                             executions_cpu_s=pytest.approx(100 * 1.0))
    # LCMD's own selection: 0.3 s at n = 3000, linear in n (n = 1..100 here: 0.3 x 5050 / 3000 in all)
    with_lcmd = group_cost([RunConfig(task="one_sphere", strategy="lcmd", n_iter=100)] + runs[1:], model())
    assert with_lcmd.cpu_s - cost.cpu_s == pytest.approx(0.3 * 5050 / 3000)


def test_a_peers_price_is_linear_between_the_measured_n_and_held_beyond_them():
    points = {"100": 1.0, "300": 3.0}
    n = np.array([50.0, 200.0, 1000.0])
    assert price_at(points, n, through_zero=True) == pytest.approx([0.5, 2.0, 3.0])  # below: to zero at n = 0
    assert price_at(points, n, through_zero=False) == pytest.approx([1.0, 2.0, 3.0])  # below: held


def test_auto_prices_the_peers_as_its_exact_gp_while_it_offers_one_and_as_the_svdkl_beyond():
    prices = {"svdkl": {"3": {"linear_s": {"maxdet": {"3000": 0.3}}}},
              "exact_gp": {"3": {"linear_s": {"maxdet": {"100": 1.0}}, "fixed_s": {"ivr": {"100": 0.5, "300": 1.5}}}}}
    auto = [RunConfig(task="examples/throw.py:TASK", strategy=strategy, n_iter=100, settings=("auto_exact_max=50",))
            for strategy in ("maxdet", "ivr", "musel")]
    n = np.arange(1.0, 101.0)
    cost = peer_select_cpu_s(auto, n, model(peer_select=prices))
    # n <= 50 on the exact GP: maxdet n / 100 x 1.0, IVR held below its least n at 0.5; beyond, the SVDKL prices
    # maxdet at 0.3 n / 3000 and has no IVR price; musel is no peer
    expected = np.where(n <= 50, n / 100 + 0.5, 0.3 * n / 3000)
    assert cost == pytest.approx(expected)
    # a family the benchmark did not measure is priced as the SVDKL
    exact = [dataclasses.replace(c, settings=("model=exact_gp",)) for c in auto]
    assert peer_select_cpu_s(exact, n, model(peer_select={"svdkl": prices["svdkl"]})) == pytest.approx(0.3 * n / 3000)


def test_the_peers_are_priced_at_the_tasks_number_of_effects_or_the_nearest_scaled_to_it():
    # the box has three effects (dx, dy, turn), one_sphere two; prices measured at two and at four effects
    prices = {"exact_gp": {"2": {"linear_s": {"maxdet": {"100": 1.0}}}, "4": {"linear_s": {"maxdet": {"100": 3.0}}}},
              "svdkl": {"2": {"linear_s": {"maxdet": {"100": 0.1}}}}}
    n = np.array([100.0])

    def maxdet(task):
        runs = [RunConfig(task=task, strategy="maxdet", n_iter=1, settings=("model=exact_gp",))]
        return peer_select_cpu_s(runs, n, model(peer_select=prices))[0]
    assert maxdet("one_sphere") == pytest.approx(1.0)           # measured at its two effects
    assert maxdet("box") == pytest.approx(3.0 * 3 / 4)          # 2 and 4 are as near: the larger, scaled by 3/4
    assert prices_for_effects(prices["exact_gp"], 1) == (prices["exact_gp"]["2"], 0.5)
    assert prices_for_effects(prices["exact_gp"], 7) == (prices["exact_gp"]["4"], 1.75)
    assert prices_for_effects(prices["exact_gp"], None) == (prices["exact_gp"]["2"], 1.0)  # unknown: as measured


def test_a_push_task_the_calibration_did_not_run_pushes_beside_the_groups_work_at_its_measured_cost():
    box = [RunConfig(task="box", seed=s, n_iter=100, settings=("model=svdkl",)) for s in range(10)]
    # unpriced, its pushes would cost nothing; measured at 0.1 s a push, they overlap as one_sphere's do (above)
    assert group_cost(box, model(), execute_s={"box": 0.1}) == group_cost(
        [RunConfig(task="one_sphere", seed=s, n_iter=100) for s in range(10)], model())


def test_a_task_of_your_own_executes_in_the_groups_process_at_its_measured_cost():
    runs = [RunConfig(task="examples/throw.py:TASK", seed=s, n_iter=100) for s in range(10)]
    cost = group_cost(runs, model(), execute_s={"examples/throw.py:TASK": 0.05})
    # auto's round: batched 1.0 + own 1.0 + 10 executions of 0.05 s, one after another
    assert cost == GroupCost(alone_s=pytest.approx(3.0 + 100 * 2.5), cpu_s=pytest.approx(3.0 + 100 * 2.5),
                             executions_cpu_s=pytest.approx(100 * 0.5))


def test_the_study_estimate_adds_the_test_grids_and_scales_by_the_efficiency():
    group = [RunConfig(task="one_sphere", seed=s, n_iter=100) for s in range(10)]
    alone = estimate_study_s([group], workers=2, model=model())
    assert alone == pytest.approx(3.0 + 120.0)
    with_grid = estimate_study_s([group], workers=2, grid_pushes={"one_sphere": 1000}, model=model(efficiency=1.1))
    assert with_grid == pytest.approx(1.1 * (1000 * 0.1 / 2 + alone))


def test_the_floor_is_the_studys_cpu_and_its_executions_cpu_spread_over_every_core():
    groups = [[RunConfig(task="one_sphere", seed=s, n_iter=100) for s in range(10)]] * 3
    floor = study_floor(groups, grid_pushes={"one_sphere": 1000}, model=model())
    # each group: 3 s to start, 100 rounds of 2.0 s of CPU, 1.0 s of it in 10 pushes; the grid 1000 pushes of 0.1 s;
    # all over 2 cores, however the estimate says the groups overlap (and whatever its efficiency)
    assert floor == Floor(cpu_s=pytest.approx((100 + 3 * 203) / 2), executions_s=pytest.approx((100 + 3 * 100) / 2))
    assert estimate_study_s(groups, workers=2, grid_pushes={"one_sphere": 1000}, model=model()) > floor.cpu_s


def test_calibration_windows_price_a_round_and_a_push_from_two_timing_rows():
    rows = [{"rounds": 0, "samples": 1, "members": 10, "wall_s": 0.0, "cpu_s": 1.0, "batched_cpu_s": 0.5,
             "worlds_cpu_s": 2.0},
            {"rounds": 100, "samples": 101, "members": 10, "wall_s": 40.0, "cpu_s": 51.0, "batched_cpu_s": 20.5,
             "worlds_cpu_s": 32.0}]
    [window] = windows(rows, executions_per_round=10, own_execute_s=0.0)
    assert window == pytest.approx({"n": 51, "group_cpu_s": 0.5, "batched_cpu_s": 0.2, "execute_cpu_s": 0.03})
    [own] = windows(rows, executions_per_round=10, own_execute_s=0.01)  # a task of your own's executions apart
    assert own["group_cpu_s"] == pytest.approx(0.4)
