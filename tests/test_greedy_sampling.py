"""GSy and iGS (musel_ros.selection.greedy_sampling) against scikit-activeml's GreedySamplingTarget, the reference
implementation of Wu, Lin & Huang 2019, and against a hand-worked multi-output example."""
import numpy as np
import pytest
from skactiveml.base import SkactivemlRegressor
from skactiveml.pool import GreedySamplingTarget

from musel_ros.selection.greedy_sampling import greedy_sampling
from musel_ros.selection.selector import Selector
from musel_ros.world.config import WorldConfig

SKACTIVEML_METHOD = {"gsy": "GSy", "igs": "GSi"}  # scikit-activeml calls iGS "GSi"


class GivenPredictions(SkactivemlRegressor):
    """A regressor that answers the predictions it was given for the candidates (so both sides rank the same f)."""

    def __init__(self, candidates=None, predictions=None):
        super().__init__()
        self.candidates, self.predictions = candidates, predictions

    def fit(self, X, y, sample_weight=None):
        return self

    def predict(self, X):
        index = [int(np.flatnonzero((self.candidates == row).all(axis=1))[0]) for row in X]
        return self.predictions[index]


@pytest.mark.parametrize("strategy", ["gsy", "igs"])
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_picks_equal_scikit_activeml_given_the_same_predictions(strategy, seed):
    rng = np.random.default_rng(seed)
    train, candidates = rng.random((40, 4)), rng.random((200, 4))
    observed, predicted = rng.normal(size=40), rng.normal(size=200)
    reference = GreedySamplingTarget(method=SKACTIVEML_METHOD[strategy], random_state=0)
    expected, utilities = reference.query(train, observed, GivenPredictions(candidates, predicted), fit_reg=False,
                                          candidates=candidates, batch_size=5, return_utilities=True)
    picks, scores, initial = greedy_sampling(strategy, 5, candidates, predicted[:, None], train, observed[:, None],
                                             np.random.default_rng(9))
    assert picks.tolist() == expected.tolist()
    np.testing.assert_allclose(initial, utilities[0], rtol=0, atol=1e-10)  # sklearn: |a|^2+|b|^2-2ab
    np.testing.assert_allclose(scores, [utilities[i, pick] for i, pick in enumerate(expected)], rtol=0, atol=1e-10)


def test_a_hand_worked_two_effect_example():
    """One training sample at the origin with effect (0, 0). Candidates (input -> predicted effect):
    (1, 0) -> (3, 4): output distance 5, times input distance 1 = 5;
    (0, 2) -> (1, 0): 1 and 2;  (5, 0) -> (0, 0.9): 0.9 and 4.5.
    GSy takes the first, then the second (its distance to the first's prediction, 4.47, leaves it at 1 > 0.9);
    iGS takes the first, then the third (4.5 > 2: the second stays at 2, its product with the first is 10)."""
    train, observed = np.zeros((1, 2)), np.zeros((1, 2))
    candidates = np.array([[1.0, 0.0], [0.0, 2.0], [5.0, 0.0]])
    predicted = np.array([[3.0, 4.0], [1.0, 0.0], [0.0, 0.9]])
    gsy = greedy_sampling("gsy", 2, candidates, predicted, train, observed, np.random.default_rng(0))
    igs = greedy_sampling("igs", 2, candidates, predicted, train, observed, np.random.default_rng(0))
    assert gsy[0].tolist() == [0, 1] and gsy[1].tolist() == pytest.approx([5.0, 1.0])
    assert igs[0].tolist() == [0, 2] and igs[1].tolist() == pytest.approx([5.0, 4.5])
    assert igs[2].tolist() == pytest.approx([5.0, 2.0, 4.5])


def test_without_training_data_the_picks_spread_out_in_the_output_space():
    predicted = np.array([[0.0], [0.1], [1.0]])
    picks, _, initial = greedy_sampling("gsy", 2, np.zeros((3, 1)), predicted, np.zeros((0, 1)), np.zeros((0, 1)),
                                        np.random.default_rng(0))
    farthest_from_the_first = np.argmax(np.abs(predicted[:, 0] - predicted[picks[0], 0]))
    assert np.isinf(initial).all() and picks[1] == farthest_from_the_first


def test_the_selector_ranks_a_peer_by_its_distance_and_logs_the_paper_factors():
    space = WorldConfig().task_space()
    selector = Selector(space)
    train = space.sample(5, np.random.default_rng(1))
    pending = selector.begin("gsy", 50, 3, 7, 1, train, np.full(5, 0.2), np.zeros((5, 2)))
    mean = np.zeros((50, 2))
    mean[[8, 30, 2]] = [[0.3, 0.0], [0.0, -0.2], [0.1, 0.0]]  # the only effects away from the observed ones
    sigma = np.linspace(1.0, 2.0, 50)
    selection, lp = selector.finish(pending, sigma, mean)
    assert selection.picks.tolist() == [8, 30, 2]
    assert selection.pick_utility.tolist() == pytest.approx([0.3, 0.2, 0.1])
    assert selection.pick_sigma.tolist() == sigma[[8, 30, 2]].tolist()
    assert np.all(selection.pick_min_distance > 0)
    assert selection.pick_learning_progress.tolist() == lp[[8, 30, 2]].tolist()
