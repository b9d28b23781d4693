"""Selection core: LP (Eqs. 6-7), MD (Eq. 5), U_model (Eq. 8), the strategies and greedy top-k, without ROS."""
import math

import numpy as np
import pytest

from musel_ros.selection.config import SelectorConfig
from musel_ros.selection.distance import min_distance
from musel_ros.selection.learning_progress import LearningProgress, history_slope
from musel_ros.selection.utility import select_top_k, utility
from musel_ros.selection.strategies import PAPER_STRATEGIES, check_request, factors

LOWER, UPPER = np.array([-1.0, 0.0, 0.0]), np.array([1.0, 1.0, 1.0])


def lp_after(errors_per_round, window=10, **reading):
    """LP of one region (the whole box) after one update per listed error."""
    lp = LearningProgress(LOWER, UPPER, bins=(1, 1, 1), window=window, **reading)
    for e in errors_per_round:
        lp.update([[0.0, 0.5, 0.5]], [e])
    return lp.region_values()[0]


HALVING_M = np.linspace(0.02, 0.01, 10)  # a region's error halves linearly over the window, 2 cm -> 1 cm


def test_decreasing_error_gives_lp_from_the_slope():
    # E = 1.0, 0.8, ..., slope -0.2 per round: (2/pi) atan(0.2) = 0.125666 (worked by hand).
    assert lp_after([1.0, 0.8, 0.6, 0.4]) == pytest.approx(0.125666, abs=1e-6)


def test_normalized_lp_is_units_free_and_a_halving_gives_about_0_41():
    # slope -0.01/9 m per round, window mean 0.015 m: m~ = 10 (-0.001111) / 0.015 = -0.7407; (2/pi) atan(0.7407) = 0.4059
    in_metres = lp_after(HALVING_M, normalization="window_mean")
    in_millimetres = lp_after(1e3 * HALVING_M, normalization="window_mean")
    assert in_metres == pytest.approx(0.40588, abs=1e-4) and in_millimetres == pytest.approx(in_metres, rel=1e-12)


def test_the_raw_slope_collapses_lp_at_metre_scale():
    """The literal reading (lp_normalization none): the same halving in metres gives LP ~ 7e-4, in mm ~ 0.41."""
    assert lp_after(HALVING_M) == pytest.approx(7.0736e-4, rel=1e-3)
    assert lp_after(1e3 * HALVING_M) > 0.4


def test_normalized_lp_of_a_flat_or_noisy_flat_error_is_at_or_near_the_floor():
    noisy = 0.01 + 1e-4 * np.random.default_rng(0).standard_normal(10)
    assert lp_after(np.full(10, 0.01), normalization="window_mean") == pytest.approx(1e-4)
    assert lp_after(noisy, normalization="window_mean") < 0.05
    assert lp_after(0.9 * HALVING_M[::-1], normalization="window_mean") == pytest.approx(1e-4)  # rising error


def test_new_samples_history_grows_only_where_new_samples_arrived():
    low, high = [-0.5, 0.5, 0.5], [0.5, 0.5, 0.5]
    readings = {rule: LearningProgress(LOWER, UPPER, bins=(2, 1, 1), history=rule)
                for rule in ("every_round", "new_samples")}
    for lp in readings.values():
        lp.update([low, high], [0.2, 0.3])
        lp.update([low, high, low], [0.1, 0.3, 0.1])  # only the low region got a new sample
    assert readings["every_round"].lengths.tolist() == [2, 2]
    assert readings["new_samples"].lengths.tolist() == [2, 1]


def test_min_history_holds_lp_at_one_until_enough_points():
    assert lp_after([0.3, 0.2], min_history=3) == 1.0
    assert lp_after([0.3, 0.2, 0.1], min_history=3) == pytest.approx(0.063451, abs=1e-6)  # (2/pi) atan(0.1)


def test_flat_error_gives_the_floor():
    assert lp_after([0.5, 0.5, 0.5]) == pytest.approx(1e-4)


def test_increasing_error_gives_the_floor():
    assert lp_after([0.1, 0.2, 0.4]) == pytest.approx(1e-4)


def test_short_history_gives_one():
    assert lp_after([]) == 1.0 and lp_after([0.3]) == 1.0


def test_a_steep_decrease_gives_lp_just_below_one():
    # slope -100 per round: (2/pi) atan(100) = 0.993634 (worked by hand); Eq. 7 never exceeds 1.
    assert lp_after([100.0, 0.0]) == pytest.approx(0.993634, abs=1e-6)


def test_only_the_last_p_points_count():
    # Rising first, then falling: with p = 3 only the falling tail is seen.
    assert lp_after([0.1, 0.5, 0.9, 0.6, 0.3], window=3) == pytest.approx(0.185547, abs=1e-6)  # (2/pi) atan(0.3)


def test_slope_is_least_squares_over_t():
    history = np.array([[1.0, 3.0, 2.0, np.nan]])
    assert history_slope(history, np.array([3]))[0] == pytest.approx(np.polyfit([1, 2, 3], [1, 3, 2], 1)[0])


def test_regions_average_the_errors_of_their_inputs_only():
    lp = LearningProgress(LOWER, UPPER, bins=(2, 1, 1))
    low, high = [-0.5, 0.5, 0.5], [0.5, 0.5, 0.5]
    lp.update([low, low, high], [1.0, 3.0, 5.0])
    lp.update([low, high], [1.0, 5.0])
    assert lp.latest_errors().tolist() == [1.0, 5.0]
    assert lp.history[0, :2].tolist() == [2.0, 1.0]
    values = lp([low, high])
    assert values[0] == pytest.approx(-(2 / math.pi) * math.atan(-1.0)) and values[1] == pytest.approx(1e-4)


def test_region_edges_fall_inside():
    lp = LearningProgress(LOWER, UPPER, bins=(7, 7, 7))
    assert lp.regions([UPPER, LOWER]).tolist() == [7 ** 3 - 1, 0]


def test_min_distance_equals_brute_force():
    rng = np.random.default_rng(0)
    candidates, train = rng.random((300, 4)), rng.random((1000, 4))
    brute = np.sqrt(((candidates[:, None, :] - train[None, :, :]) ** 2).sum(-1)).min(1)
    assert np.allclose(min_distance(candidates, train), brute, rtol=0, atol=1e-12)
    assert np.array_equal(min_distance(train[:5], train), np.zeros(5))
    assert np.array_equal(min_distance(candidates, np.zeros((0, 4))), np.ones(300))


def test_md_strategy_picks_the_candidate_farthest_from_the_data():
    rng = np.random.default_rng(1)
    candidates, train = rng.random((200, 4)), rng.random((50, 4))
    flat = np.ones(200)
    pick = select_top_k("md", 1, candidates, train, flat, flat, rng).picks[0]
    assert pick == np.argmax(min_distance(candidates, train))


def test_each_strategys_utility_on_a_hand_worked_example():
    s, l, p = np.array([1.0, 2.0, 3.0]), np.array([3.0, 2.0, 1.0]), np.array([1.0, 1.0, 0.5])
    expected = {"musel": [3, 4, 1.5], "musel-no-sigma": [3, 2, 0.5], "musel-no-lp": [3, 4, 3],
                "musel-no-md": [1, 2, 1.5], "sigma": [1, 2, 3], "lp": [1, 1, 0.5], "md": [3, 2, 1], "random": [1, 1, 1]}
    assert set(expected) == set(PAPER_STRATEGIES)
    for strategy, values in expected.items():
        assert utility(strategy, s, l, p).tolist() == values, strategy


@pytest.mark.parametrize("strategy", [s for s in PAPER_STRATEGIES if s != "musel"])  # musel uses every factor
def test_each_strategy_ignores_the_factors_it_does_not_use(strategy):
    rng = np.random.default_rng(3)
    candidates, train = rng.random((100, 4)), rng.random((20, 4))
    s, p = rng.random(100) + 0.1, rng.random(100) + 0.1
    used = factors(strategy)
    base = select_top_k(strategy, 3, candidates, train, s, p, np.random.default_rng(9)).picks
    changed = select_top_k(strategy, 3, candidates, train,
                           s if "sigma" in used else rng.random(100) + 0.1,
                           p if "lp" in used else rng.random(100) + 0.1, np.random.default_rng(9)).picks
    assert np.array_equal(base, changed)


def test_random_strategy_is_uniform_over_candidates():
    candidates = np.random.default_rng(4).random((10, 4))
    counts = np.zeros(10)
    rng = np.random.default_rng(5)
    for _ in range(2000):
        counts[select_top_k("random", 1, candidates, candidates[:2], np.ones(10), np.ones(10), rng).picks[0]] += 1
    assert counts.min() > 140 and counts.max() < 260  # 200 expected each


def test_batch_picks_spread_out():
    rng = np.random.default_rng(6)
    candidates = rng.random((500, 4))
    train = rng.random((5, 4))
    sigma = np.exp(-20 * ((candidates[:, 2:] - 0.8) ** 2).sum(1))  # one sharp sigma bump at (0.8, 0.8)
    picks = select_top_k("musel-no-lp", 10, candidates, train, sigma, np.ones(500), rng).picks
    naive = np.argsort(-(sigma * min_distance(candidates, train)))[:10]
    gaps = [np.linalg.norm(candidates[a] - candidates[b]) for a in picks for b in picks if a < b]
    naive_gaps = [np.linalg.norm(candidates[a] - candidates[b]) for a in naive for b in naive if a < b]
    assert len(set(picks.tolist())) == 10
    assert min(gaps) > min(naive_gaps)


def test_selection_is_deterministic_with_a_seed():
    rng = np.random.default_rng(7)
    args = (rng.random((100, 4)), rng.random((30, 4)), np.ones(100), np.ones(100))
    a = select_top_k("musel", 5, *args, np.random.default_rng(11)).picks
    b = select_top_k("musel", 5, *args, np.random.default_rng(11)).picks
    assert np.array_equal(a, b)


def test_pick_factors_report_what_the_pick_was_chosen_with():
    rng = np.random.default_rng(8)
    candidates, train = rng.random((100, 4)), rng.random((30, 4))
    s, p = rng.random(100), rng.random(100)
    sel = select_top_k("musel", 4, candidates, train, s, p, rng)
    assert sel.pick_sigma.tolist() == s[sel.picks].tolist() and sel.pick_learning_progress.tolist() == p[sel.picks].tolist()
    assert sel.pick_min_distance[0] == min_distance(candidates[sel.picks[:1]], train)[0]  # brute force below
    assert sel.pick_min_distance[1] == pytest.approx(min(np.linalg.norm(train - candidates[sel.picks[1]], axis=1).min(),
                                                         np.linalg.norm(candidates[sel.picks[0]] - candidates[sel.picks[1]])))


@pytest.mark.parametrize("request_args, words", [
    (("greedy", 10, 1), "unknown strategy"),
    (("musel", 0, 1), "m_cand"),
    (("musel", 5, 6), "k must be"),
    (("musel", 5, 0), "k must be"),
])
def test_bad_selection_requests_are_refused(request_args, words):
    with pytest.raises(ValueError, match=words):
        check_request(*request_args)


@pytest.mark.parametrize("kwargs, words", [(dict(lp_window=1), "lp_window"), (dict(lp_bins=(7, 0)), "lp_bins"),
                                           (dict(lp_bins=()), "lp_bins"), (dict(lp_floor=0.0), "lp_floor")])
def test_bad_lp_settings_are_refused(kwargs, words):
    with pytest.raises(ValueError, match=words):
        SelectorConfig(**kwargs)


def test_lp_bins_are_one_count_for_every_dimension_or_one_per_dimension():
    from musel_ros.selection.selector import Selector
    from musel_ros.world.config import WorldConfig

    space = WorldConfig().task_space()
    assert Selector(space).progress.n_regions == 7 ** 3  # the paper's 7 x 7 x 7 from the default of one count
    assert tuple(Selector(space, SelectorConfig(lp_bins=(3, 4, 5))).progress.bins) == (3, 4, 5)
    with pytest.raises(ValueError, match="3 input dimensions"):
        Selector(space, SelectorConfig(lp_bins=(7, 7)))


def test_selector_updates_lp_once_per_new_round_and_starts_over_after_a_reset():
    from musel_ros.selection.selector import Selector
    from musel_ros.world.config import WorldConfig

    selector = Selector(WorldConfig().task_space())
    raw = selector.task_space.sample(20, np.random.default_rng(0))
    assert selector.observe(1, raw, np.full(20, 0.5))
    assert not selector.observe(1, raw, np.full(20, 0.1)), "the same round is not a new LP point"
    assert selector.observe(2, raw, np.full(20, 0.3))
    assert selector.progress.lengths.max() == 2
    assert selector.observe(1, raw, np.full(20, 0.3)), "a lower round means the learner was reset"
    assert selector.progress.lengths.max() == 1


def test_begin_draws_the_requests_candidates_and_finish_ranks_them_with_the_given_sigma():
    from musel_ros.selection.selector import Selector
    from musel_ros.world.config import WorldConfig

    space = WorldConfig().task_space()
    selector = Selector(space)
    train = space.sample(5, np.random.default_rng(1))
    pending = selector.begin("sigma", 50, 2, 7, 1, train, np.full(5, 0.2), np.zeros((5, 2)))
    assert pending.lp_updated and selector.progress.lengths.max() == 1
    assert np.array_equal(pending.candidates, space.sample(50, np.random.default_rng(7)))
    sigma = np.zeros(50)
    sigma[[13, 41]] = [2.0, 1.0]  # the sigma strategy must take exactly these two, best first
    selection, lp = selector.finish(pending, sigma, np.zeros((50, 2)))
    assert selection.picks.tolist() == [13, 41] and lp.shape == (50,)
    with pytest.raises(ValueError, match="seed must be >= 0"):
        selector.begin("sigma", 50, 2, -1, 1, train, np.full(5, 0.2), np.zeros((5, 2)))


def test_the_acquisition_reading_appends_each_new_samples_own_error_and_skips_the_unpredicted():
    low, high = [-0.5, 0.5, 0.5], [0.5, 0.5, 0.5]
    lp = LearningProgress(LOWER, UPPER, bins=(2, 1, 1), window=3, history="acquisition")
    lp.append_new([low, high], [np.nan, np.nan])       # the initial samples: nobody predicted them
    lp.append_new([low, low, high], [0.4, 0.3, 0.25])  # one point per sample, in order
    lp.append_new([low, low], [0.2, 0.1])              # the window keeps the last 3
    assert lp.lengths.tolist() == [3, 1] and lp.seen == 7
    assert lp.history[0].tolist() == [0.3, 0.2, 0.1] and lp.history[1, 0] == 0.25
    assert lp.region_values()[0] == pytest.approx(-(2 / math.pi) * math.atan(-0.1))  # slope -0.1 per sample
    assert lp.region_values()[1] == 1.0  # one point: not fitted yet


def test_the_selector_measures_a_pick_by_the_prediction_it_was_picked_with():
    """Pick two candidates with the predictions given to finish; add them with effects; the next round's update
    appends ||prediction - effect|| of each to its region: 0.5 (a 3-4-5 triangle) and 0.1."""
    from musel_ros.selection.selector import Selector
    from musel_ros.world.config import WorldConfig

    space = WorldConfig().task_space()
    selector = Selector(space, SelectorConfig(lp_history="acquisition", lp_bins=(1,)))
    train = space.sample(5, np.random.default_rng(1))
    pending = selector.begin("sigma", 50, 2, 7, 1, train, np.full(5, 0.2), np.zeros((5, 2)))
    sigma, mean = np.zeros(50), np.zeros((50, 2))
    sigma[[13, 41]] = [2.0, 1.0]
    mean[13], mean[41] = [0.1, 0.0], [0.0, -0.1]
    selection, _ = selector.finish(pending, sigma, mean)
    assert selector.progress.lengths.tolist() == [0]  # the 5 initial samples were nobody's picks
    picked = pending.candidates[selection.picks]
    grown = np.concatenate([train, picked])
    effects = np.concatenate([np.zeros((5, 2)), [[0.4, 0.4], [0.0, 0.0]]])
    selector.begin("sigma", 50, 2, 8, 2, grown, np.full(7, 0.2), effects)
    assert selector.progress.history[0, :2].tolist() == pytest.approx([0.5, 0.1])
