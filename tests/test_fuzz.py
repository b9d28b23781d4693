"""Property-based requests against every service of the real nodes (one process, DDS): random and malformed
inputs (NaN, inf, huge and empty arrays, mismatched lengths, unknown names) each get an answer — success=false with
a message when invalid — and the node still serves a valid request afterwards."""
import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from rclpy.executors import MultiThreadedExecutor

from musel_msgs.srv import AddExperiences, Checkpoint, Predict, Push, PushBatch, Reset, Select, Train
from musel_ros.selection.strategies import STRATEGIES
from rosutil import Graph

EXAMPLES = 15  # per service: enough to hit every kind of bad value, small enough for CI
FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture])

floats = st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64),
                   st.sampled_from([0.0, 0.5, -0.1, 1e308, -1e308, 1e-300]))
float_lists = st.lists(floats, max_size=40)
row_counts = st.one_of(st.integers(0, 4), st.sampled_from([2 ** 32 - 1, 10 ** 6]))
names = st.one_of(st.sampled_from(STRATEGIES), st.text(max_size=12))


@pytest.fixture(scope="module")
def graph():
    import rclpy

    from learner_node.node import LearnerNode
    from selector_node.node import SelectorNode
    from sim_node.node import SimNode

    context = rclpy.context.Context()
    rclpy.init(context=context)
    learner, selector = LearnerNode(context=context), SelectorNode(context=context)
    g = Graph(context, SimNode(context=context), learner, selector, executor=MultiThreadedExecutor(context=context))
    g.spin_until(lambda: learner.model is not None and selector.selector is not None)
    raw = np.array([[0.0, 0.5, 0.0], [0.3, 0.6, 0.1], [-0.4, 0.55, -0.1]])
    g.call(AddExperiences, "/musel/learner/add_experiences",
           AddExperiences.Request(rows=3, inputs=raw.ravel().tolist(), effects=[0.1, 0.0, 0.05, 0.02, 0.0, -0.03]))
    g.call(Train, "/musel/learner/train", Train.Request(rounds=1))
    yield g
    g.close()
    rclpy.shutdown(context=context)


def still_serves(graph):
    assert graph.call(Push, "/musel/sim/push", Push.Request(alpha=0.0, pos_x=0.5, pos_y=0.0)).success
    assert graph.call(Predict, "/musel/learner/predict", Predict.Request(rows=1, inputs=[0.0, 0.5, 0.0])).success
    assert graph.call(Select, "/musel/selector/select",
                      Select.Request(strategy="musel", m_cand=20, k=1, seed=0, run_id="test")).success


def answered(response, valid: bool):
    assert isinstance(response.message, str)
    if not response.success:
        assert response.message, "a refusal says why"
    if valid:
        assert response.success, response.message


def finite(values):
    return all(math.isfinite(v) for v in values)


@FUZZ
@given(alpha=floats, x=floats, y=floats)
def test_push_fuzz(graph, alpha, x, y):
    response = graph.call(Push, "/musel/sim/push", Push.Request(alpha=alpha, pos_x=x, pos_y=y))
    answered(response, valid=False)
    still_serves(graph)


@FUZZ
@given(rows=row_counts, inputs=float_lists)
def test_push_batch_fuzz(graph, rows, inputs):
    response = graph.call(PushBatch, "/musel/sim/push_batch", PushBatch.Request(rows=rows, inputs=inputs))
    answered(response, valid=False)
    if response.success:
        assert len(response.effects) == 2 * rows and rows * 3 == len(inputs) and finite(inputs)
    still_serves(graph)


@FUZZ
@given(rows=row_counts, inputs=float_lists, effects=float_lists)
def test_add_experiences_fuzz(graph, rows, inputs, effects):
    before = graph.call(Predict, "/musel/learner/predict", Predict.Request(rows=1, inputs=[0.0, 0.5, 0.0]))
    response = graph.call(AddExperiences, "/musel/learner/add_experiences",
                          AddExperiences.Request(rows=rows, inputs=inputs, effects=effects))
    answered(response, valid=False)
    if response.success:
        assert rows > 0 and len(inputs) == 3 * rows and len(effects) == 2 * rows
        assert finite(inputs) and finite(effects)
    assert before.success
    still_serves(graph)


@FUZZ
@given(rows=row_counts, inputs=float_lists)
def test_predict_fuzz(graph, rows, inputs):
    response = graph.call(Predict, "/musel/learner/predict", Predict.Request(rows=rows, inputs=inputs))
    answered(response, valid=False)
    if response.success:
        assert len(response.sigma) == rows and all(s >= 0 for s in response.sigma)
    still_serves(graph)


@FUZZ
@given(rounds=st.one_of(st.integers(0, 3), st.sampled_from([101, 2 ** 32 - 1])))
def test_train_fuzz(graph, rounds):
    response = graph.call(Train, "/musel/learner/train", Train.Request(rounds=rounds))
    answered(response, valid=rounds <= 3)
    assert response.success == (rounds <= 100)
    still_serves(graph)


@FUZZ
@given(strategy=names, m_cand=st.one_of(st.integers(0, 600), st.sampled_from([2 ** 32 - 1])),
       k=st.one_of(st.integers(0, 10), st.sampled_from([2 ** 32 - 1])),
       seed=st.integers(-2 ** 63, 2 ** 63 - 1), candidates=st.booleans())
def test_select_fuzz(graph, strategy, m_cand, k, seed, candidates):
    response = graph.call(Select, "/musel/selector/select", Select.Request(
        strategy=strategy, m_cand=m_cand, k=k, seed=seed, return_candidates=candidates, run_id="fuzz"))
    valid = strategy in STRATEGIES and 1 <= k <= m_cand <= 100_000 and seed >= 0
    answered(response, valid=valid)
    if response.success:
        assert len(response.selected) == 3 * k
    still_serves(graph)


@FUZZ
@given(path=st.one_of(st.text(max_size=30), st.sampled_from(["", "/", "/proc/none/x.pt", "\x00bad"])))
def test_load_checkpoint_fuzz(graph, path):
    response = graph.call(Checkpoint, "/musel/learner/load_checkpoint", Checkpoint.Request(path=path))
    answered(response, valid=False)
    still_serves(graph)


@FUZZ
@given(seed=st.integers(-2 ** 63, 2 ** 63 - 1))
def test_reset_fuzz(graph, seed):
    response = graph.call(Reset, "/musel/learner/reset", Reset.Request(seed=seed))
    answered(response, valid=seed >= 0)
    graph.call(AddExperiences, "/musel/learner/add_experiences",
               AddExperiences.Request(rows=1, inputs=[0.0, 0.5, 0.0], effects=[0.1, 0.0]))
    still_serves(graph)


class Unexpected(Exception):
    """An exception type no handler of any node knows."""


@pytest.mark.parametrize("node, attribute, call", [
    (0, "world", lambda g: g.call(Push, "/musel/sim/push", Push.Request(alpha=0.0, pos_x=0.5, pos_y=0.0))),
    (1, "model", lambda g: g.call(Predict, "/musel/learner/predict", Predict.Request(rows=1, inputs=[0.0, 0.5, 0.0]))),
    (2, "selector", lambda g: g.call(Select, "/musel/selector/select",
                                     Select.Request(strategy="musel", m_cand=20, k=1, seed=0, run_id="test"))),
])
def test_an_unexpected_exception_in_a_callback_is_answered_and_the_node_keeps_serving(graph, node, attribute, call):
    """The one guard of musel_ros.ros.node_support.serve: every node turns any exception into success=false."""
    class Exploding:
        def __getattr__(self, name):
            def explode(*args, **kwargs):
                raise Unexpected(f"injected into {attribute}.{name}")
            return explode

    owner = graph.nodes[node]
    real = getattr(owner, attribute)
    setattr(owner, attribute, Exploding())
    try:
        response = call(graph)
    finally:
        setattr(owner, attribute, real)
    assert not response.success and response.message.startswith("internal error: Unexpected: injected into")
    still_serves(graph)


def test_loading_existing_files_that_are_not_checkpoints_is_refused(graph, tmp_path):
    learner = graph.nodes[1]
    inside = Path(learner.checkpoint_dir)
    inside.mkdir(parents=True, exist_ok=True)
    (inside / "notes.txt").write_text("root:x:0:0:root:/root:/bin/bash\n")
    (inside / "empty.pt").write_bytes(b"")
    for path in ["notes.txt", "empty.pt", str(inside / "notes.txt"), "/etc/passwd", "../../etc/passwd", "."]:
        response = graph.call(Checkpoint, "/musel/learner/load_checkpoint", Checkpoint.Request(path=path))
        answered(response, valid=False)
    still_serves(graph)
