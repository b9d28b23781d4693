"""learner_node over DDS, with a real sim_node in the same process for the task description."""
import numpy as np
import pytest

from musel_msgs.msg import TrainingStatus
from musel_msgs.srv import AddExperiences, Checkpoint, Predict, Reset, Train, TrainingErrors
from musel_ros.world.config import WorldConfig
from rosutil import Graph

L = "/musel/learner/"
N_SAMPLES, N_CANDIDATES = 40, 500


def smooth_effects(raw):
    return np.column_stack([0.1 * np.cos(raw[:, 0]) * raw[:, 1], 0.1 * np.sin(raw[:, 0]) + raw[:, 2]])


@pytest.fixture
def checkpoint_dir(tmp_path):
    return tmp_path / "checkpoints"


@pytest.fixture
def graph(ros_context, checkpoint_dir):
    from learner_node.node import LearnerNode
    from sim_node.node import SimNode

    learner = LearnerNode(overrides={"checkpoint_dir": str(checkpoint_dir)}, context=ros_context)
    g = Graph(ros_context, SimNode(context=ros_context), learner)
    g.spin_until(lambda: learner.model is not None)
    yield g
    g.close()


@pytest.fixture
def data():
    raw = WorldConfig().task_space().sample(N_SAMPLES, np.random.default_rng(0))
    return raw, smooth_effects(raw)


def add(graph, raw, effects):
    return graph.call(AddExperiences, L + "add_experiences", AddExperiences.Request(
        rows=len(raw), inputs=raw.ravel().tolist(), effects=np.ravel(effects).tolist()))


def predict(graph, raw):
    return graph.call(Predict, L + "predict", Predict.Request(rows=len(raw), inputs=raw.ravel().tolist()))


def test_add_train_predict_errors_round_trip(graph, data):
    raw, effects = data
    statuses = []
    graph.client_node.create_subscription(TrainingStatus, L + "training_status", statuses.append, 10)
    assert add(graph, raw, effects).n_samples == N_SAMPLES
    trained = graph.call(Train, L + "train", Train.Request(rounds=3))
    assert trained.success and trained.status.round == 3 and trained.status.samples_trained == N_SAMPLES
    assert np.isfinite(trained.status.loss)
    candidates = WorldConfig().task_space().sample(N_CANDIDATES, np.random.default_rng(1))
    p = predict(graph, candidates)
    assert p.success and len(p.mean) == len(p.std) == 2 * N_CANDIDATES and len(p.sigma) == N_CANDIDATES
    # The same data, seed and rounds in this process, without ROS, predict the same bits.
    from musel_ros.model.config import ModelConfig
    from musel_ros.model.effect_model import EffectModel

    direct = EffectModel(WorldConfig().task_space(), ModelConfig())
    direct.add(raw, effects)
    for _ in range(3):
        direct.train_round()
    expected = direct.predict(candidates)
    assert list(p.mean) == expected.mean.ravel().tolist() and list(p.sigma) == expected.sigma.tolist()
    errors = graph.call(TrainingErrors, L + "training_errors", TrainingErrors.Request())
    assert errors.success and errors.rows == N_SAMPLES and errors.round == 3
    assert np.array_equal(np.reshape(errors.inputs, (-1, 3)), raw) and np.all(np.asarray(errors.errors) >= 0)
    graph.spin_until(lambda: len(statuses) == 3)
    assert [s.round for s in statuses] == [1, 2, 3]


@pytest.mark.parametrize("rows, inputs, effects, words", [
    (2, [0.0, 0.5, 0.0], [0.0] * 4, "needs 6"),
    (1, [0.0, 0.5, 0.0], [0.0], "needs 2"),
    (0, [], [], "empty"),
    (1, [float("nan"), 0.5, 0.0], [0.0, 0.0], "not finite"),
    (1, [0.0, 0.5, 0.0], [float("inf"), 0.0], "not finite"),
])
def test_bad_experiences_are_refused_and_nothing_is_added(graph, data, rows, inputs, effects, words):
    raw, eff = data
    add(graph, raw[:3], eff[:3])
    response = graph.call(AddExperiences, L + "add_experiences",
                          AddExperiences.Request(rows=rows, inputs=inputs, effects=effects))
    assert not response.success and words in response.message
    assert add(graph, raw[3:4], eff[3:4]).n_samples == 4


def test_predict_and_train_before_any_data_are_refused(graph):
    assert "no training data" in predict(graph, np.array([[0.0, 0.5, 0.0]])).message
    response = graph.call(Train, L + "train", Train.Request(rounds=1))
    assert not response.success and "no training data" in response.message


def test_bad_predict_requests_are_refused(graph, data):
    add(graph, *data)
    assert not predict(graph, np.zeros((0, 3))).success
    bad = graph.call(Predict, L + "predict", Predict.Request(rows=2, inputs=[0.0, 0.5, 0.0]))
    assert not bad.success and "needs 6" in bad.message
    assert predict(graph, np.array([[0.0, 0.5, 0.0]])).success


def test_checkpoint_round_trip_predicts_identically(graph, data, tmp_path):
    add(graph, *data)
    graph.call(Train, L + "train", Train.Request(rounds=2))
    probe = WorldConfig().task_space().sample(50, np.random.default_rng(2))
    before = predict(graph, probe)
    path = "learner.pt"  # inside the learner's checkpoint_dir
    assert graph.call(Checkpoint, L + "save_checkpoint", Checkpoint.Request(path=path)).success
    assert graph.call(Reset, L + "reset", Reset.Request(seed=5)).success
    assert not predict(graph, probe).success
    loaded = graph.call(Checkpoint, L + "load_checkpoint", Checkpoint.Request(path=path))
    assert loaded.success, loaded.message
    after = predict(graph, probe)
    assert list(after.mean) == list(before.mean) and list(after.sigma) == list(before.sigma)


def checkpoint(graph, service, path):
    return graph.call(Checkpoint, L + service, Checkpoint.Request(path=str(path)))


def test_unknown_checkpoint_name_is_refused(graph):
    response = checkpoint(graph, "load_checkpoint", "none.pt")
    assert not response.success and "no checkpoint 'none.pt'" in response.message


def test_checkpoints_stay_inside_checkpoint_dir(graph, data, checkpoint_dir, tmp_path):
    add(graph, *data)
    outside = tmp_path / "outside.pt"
    (checkpoint_dir / "sub").mkdir(parents=True)
    (checkpoint_dir / "out").symlink_to(tmp_path)
    for name, words in [(outside, "must be a file name inside"), ("../outside.pt", "no '..'"),
                        ("out/outside.pt", "leads outside"), ("new/learner.pt", "creates no folders"), ("", "empty")]:
        response = checkpoint(graph, "save_checkpoint", name)
        assert not response.success and words in response.message, (name, response.message)
    assert not outside.exists() and not (checkpoint_dir / "new").exists()
    assert checkpoint(graph, "save_checkpoint", "sub/learner.pt").success  # a folder that exists inside is fine
    assert (checkpoint_dir / "sub" / "learner.pt").read_bytes().startswith(b"MUSEL-EFFECT-MODEL-CHECKPOINT")


def test_an_unrelated_file_is_neither_overwritten_nor_loaded(graph, data, checkpoint_dir):
    add(graph, *data)
    checkpoint_dir.mkdir(parents=True, exist_ok=True)
    unrelated = checkpoint_dir / "passwd"
    unrelated.write_text("root:x:0:0:root:/root:/bin/bash\n")
    saved = checkpoint(graph, "save_checkpoint", "passwd")
    assert not saved.success and "not a MUSEL checkpoint: not overwritten" in saved.message
    assert unrelated.read_text() == "root:x:0:0:root:/root:/bin/bash\n"
    loaded = checkpoint(graph, "load_checkpoint", "passwd")
    assert not loaded.success and "is not a MUSEL checkpoint" in loaded.message
    forged = checkpoint_dir / "forged.pt"  # the header, then garbage: torch's unpickler fails, the node does not
    forged.write_bytes(b"MUSEL-EFFECT-MODEL-CHECKPOINT\n" + bytes(range(256)))
    damaged = checkpoint(graph, "load_checkpoint", "forged.pt")
    assert not damaged.success and "damaged or truncated checkpoint" in damaged.message
    assert predict(graph, np.array([[0.0, 0.5, 0.0]])).success


def test_services_appear_only_once_the_task_description_arrived(ros_context):
    from learner_node.node import LearnerNode

    lonely = LearnerNode(overrides={"task_service": "/nowhere/describe_task"}, context=ros_context)
    g = Graph(ros_context, lonely)
    try:
        client = g.client_node.create_client(Predict, L + "predict")
        for _ in range(10):
            g.executor.spin_once(timeout_sec=0.1)
        assert lonely.model is None and not client.service_is_ready()
    finally:
        g.close()
