"""selector_node + learner_node + sim_node in one process over DDS: select round trips with real sigma.

The selector awaits the learner inside its service callback, so the graph spins in a MultiThreadedExecutor (with
a single-threaded one each await costs ~100 ms: the task resumes only on a later executor cycle)."""
import time

import numpy as np
import pytest
from rclpy.executors import MultiThreadedExecutor

from musel_msgs.msg import LearningProgressSnapshot
from musel_msgs.srv import AddExperiences, Predict, Reset, Select, Train
from musel_ros.selection.strategies import GREEDY_SAMPLING, STRATEGIES, STRATEGY_FACTORS
from musel_ros.world.config import WorldConfig
from rosutil import Graph

SELECT, M_CAND = "/musel/selector/select", 200


@pytest.fixture
def graph(ros_context):
    from learner_node.node import LearnerNode
    from selector_node.node import SelectorNode
    from sim_node.node import SimNode

    learner, selector = LearnerNode(context=ros_context), SelectorNode(context=ros_context)
    g = Graph(ros_context, SimNode(context=ros_context), learner, selector,
              executor=MultiThreadedExecutor(context=ros_context))
    g.spin_until(lambda: learner.model is not None and selector.selector is not None)
    raw = WorldConfig().task_space().sample(30, np.random.default_rng(0))
    effects = np.column_stack([0.1 * np.cos(raw[:, 0]), 0.05 * raw[:, 2]])
    g.call(AddExperiences, "/musel/learner/add_experiences", AddExperiences.Request(
        rows=len(raw), inputs=raw.ravel().tolist(), effects=effects.ravel().tolist()))
    g.call(Train, "/musel/learner/train", Train.Request(rounds=1))
    g.train_raw = raw
    yield g
    g.close()


def select(graph, strategy="musel", m_cand=M_CAND, k=1, seed=1, candidates=False):
    return graph.call(Select, SELECT, Select.Request(strategy=strategy, m_cand=m_cand, k=k, seed=seed,
                                                     return_candidates=candidates, run_id="test"))


@pytest.mark.parametrize("strategy", STRATEGIES)
def test_select_round_trip_with_real_sigma(graph, strategy):
    response = select(graph, strategy, k=3, candidates=True)
    assert response.success, response.message
    picks = np.reshape(response.selected, (-1, 3))
    assert picks.shape == (3, 3) and WorldConfig().task_space().contains(picks).all()
    assert np.all(np.asarray(response.sigma) > 0) and len(response.candidate_sigma) == M_CAND
    assert set(response.timing_names) >= {"learner_errors", "lp_update_and_sampling", "sigma", "lp_md_and_ranking"}
    # The candidates' sigma is the learner's, asked directly (another path than the selector's await).
    direct = graph.call(Predict, "/musel/learner/predict", Predict.Request(rows=M_CAND, inputs=response.candidates))
    assert list(direct.sigma) == list(response.candidate_sigma)
    if strategy in GREEDY_SAMPLING or {"sigma", "md"} & set(STRATEGY_FACTORS.get(strategy, ())):  # else: ties/none
        first = int(np.argmax(response.candidate_utility))
        assert np.array_equal(picks[0], np.reshape(response.candidates, (-1, 3))[first])  # the best one first
    if strategy == "sigma":
        assert response.utility[0] == pytest.approx(max(response.candidate_sigma))


def test_same_seed_same_selection(graph):
    assert list(select(graph, seed=4).selected) == list(select(graph, seed=4).selected)
    assert list(select(graph, seed=4).selected) != list(select(graph, seed=5).selected)


def test_lp_updates_once_per_training_round_and_is_published(graph):
    snapshots = []
    graph.client_node.create_subscription(LearningProgressSnapshot, "/musel/selector/learning_progress",
                                          snapshots.append, 10)
    first = select(graph)
    select(graph)
    graph.call(Train, "/musel/learner/train", Train.Request(rounds=1))
    second = select(graph)
    assert (first.training_round, second.training_round) == (1, 2)
    graph.spin_until(lambda: len(snapshots) >= 1)
    assert snapshots[-1].iteration == 2 and len(snapshots[-1].learning_progress) == 7 ** 3
    assert max(snapshots[-1].history_length) == 2


@pytest.mark.parametrize("fields, words", [
    (dict(strategy="greedy"), "unknown strategy"),
    (dict(m_cand=0), "m_cand"),
    (dict(k=0), "k must be"),
    (dict(m_cand=5, k=6), "k must be"),
])
def test_bad_select_requests_are_refused_and_the_node_keeps_serving(graph, fields, words):
    response = select(graph, **fields)
    assert not response.success and words in response.message
    assert select(graph).success


def test_learner_without_data_is_reported(graph):
    graph.call(Reset, "/musel/learner/reset", Reset.Request(seed=3))
    response = select(graph)
    assert not response.success and "no training data" in response.message


def test_learner_that_is_down_gives_an_answer_in_bounded_time(ros_context):
    from selector_node.node import SelectorNode
    from sim_node.node import SimNode

    selector = SelectorNode(overrides={"learner_timeout": 0.5}, context=ros_context)
    g = Graph(ros_context, SimNode(context=ros_context), selector, executor=MultiThreadedExecutor(context=ros_context))
    try:
        g.spin_until(lambda: selector.selector is not None)
        response = select(g)
        assert not response.success and "not available" in response.message
    finally:
        g.close()


def test_a_learner_that_appears_after_the_select_is_waited_for(ros_context):
    """A graph just started: this node can discover the learner's services after the orchestrator has (a graph run
    lost its reconnects so, refused 4 times in 0.15 s). The select waits for them (up to learner_timeout) and
    reaches the learner, which answers that it has no data yet."""
    from learner_node.node import LearnerNode
    from selector_node.node import SelectorNode
    from sim_node.node import SimNode

    selector = SelectorNode(overrides={"learner_timeout": 10.0}, context=ros_context)
    g = Graph(ros_context, SimNode(context=ros_context), selector, executor=MultiThreadedExecutor(context=ros_context))
    learner = None
    try:
        g.spin_until(lambda: selector.selector is not None)
        client = g.client_node.create_client(Select, SELECT)
        assert client.wait_for_service(timeout_sec=10)
        answer = client.call_async(Select.Request(strategy="musel", m_cand=M_CAND, k=1, seed=1, run_id="test"))
        started = time.monotonic()
        while time.monotonic() - started < 0.5:  # the select is waiting: no learner yet
            g.executor.spin_once(timeout_sec=0.05)
        assert not answer.done()
        learner = LearnerNode(context=ros_context)
        g.executor.add_node(learner)
        g.nodes.append(learner)
        g.spin_until(answer.done, timeout=10.0)
        assert not answer.result().success and "no training data" in answer.result().message
    finally:
        g.close()


def test_the_selectors_lp_and_md_readings_are_its_parameters(ros_context):
    """ROS parameters reach the selection (a node that ignored them would keep the defaults)."""
    from selector_node.node import SelectorNode
    from sim_node.node import SimNode

    node = SelectorNode(overrides={"lp_normalization": "window_mean", "lp_history": "new_samples",
                                   "md_space": "metres"}, context=ros_context)
    g = Graph(ros_context, SimNode(context=ros_context), node, executor=MultiThreadedExecutor(context=ros_context))
    try:
        assert node.get_parameter("lp_normalization").value == "window_mean"
        g.spin_until(lambda: node.selector is not None)
        progress = node.selector.progress
        assert (progress.normalization, progress.history_rule, node.selector.config.md_space) == (
            "window_mean", "new_samples", "metres")
    finally:
        g.close()
