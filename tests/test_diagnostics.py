"""/diagnostics (musel_ros.ros.diagnostics): each node's reports as ROS tools read them, from real nodes over DDS in
one process, after requests whose outcomes the test knows (answered, refused)."""
import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.parameter import Parameter

from musel_msgs.srv import AddExperiences, Push, Train
from musel_ros.names import DIAGNOSTICS_TOPIC
from musel_ros.ros.diagnostics import Rate, Requests, values_of
from musel_ros.world.config import WorldConfig
from rosutil import Graph

PERIOD_S = 0.1


def test_requests_report_the_worst_outcome_since_the_last_report_then_start_again():
    requests = Requests()
    requests.count(DiagnosticStatus.OK)
    requests.count(DiagnosticStatus.WARN, "refused a")
    requests.count(DiagnosticStatus.WARN, "refused b")  # the first refusal stays the news
    assert requests.report() == (DiagnosticStatus.WARN, "refused a")
    requests.count(DiagnosticStatus.WARN, "refused c")
    requests.count(DiagnosticStatus.ERROR, "internal")  # an error outranks a refusal
    assert requests.report() == (DiagnosticStatus.ERROR, "internal")
    assert requests.report() == (DiagnosticStatus.OK, "")
    assert (requests.answered, requests.refused, requests.failed) == (1, 3, 1)


def test_a_rate_is_the_count_gained_over_the_time_between_readings():
    times = iter([0.0, 2.0, 2.5])
    rate = Rate(clock=lambda: next(times))
    assert rate(10) == 5.0  # 10 in 2 s
    assert rate(11) == 2.0  # 1 in 0.5 s


@pytest.fixture
def graph(ros_context):
    from learner_node.node import LearnerNode
    from sim_node.node import SimNode

    fast = [Parameter("diagnostics_period", value=PERIOD_S)]
    learner = LearnerNode(context=ros_context, parameter_overrides=fast)
    g = Graph(ros_context, SimNode(context=ros_context, parameter_overrides=fast), learner)
    g.spin_until(lambda: learner.model is not None)
    yield g
    g.close()


def reports_after(graph, names: set[str]) -> dict:
    """The next report of each named node (statuses by name), received after this call."""
    reports = {}
    subscription = graph.client_node.create_subscription(
        DiagnosticArray, DIAGNOSTICS_TOPIC, lambda msg: reports.update({s.name: s for s in msg.status}), 10)
    graph.spin_until(lambda: names <= set(reports), timeout=10)
    graph.client_node.destroy_subscription(subscription)
    return reports


def test_each_node_reports_its_requests_and_its_work(graph):
    seen = []  # every report from here on: the first one that counts the refusal carries its news
    graph.client_node.create_subscription(DiagnosticArray, DIAGNOSTICS_TOPIC, lambda msg: seen.extend(msg.status), 10)
    graph.spin_until(lambda: any(s.name == "/musel/sim" for s in seen), timeout=10)
    space = WorldConfig().task_space()
    raw = space.sample(20, np.random.default_rng(0))
    for x in raw[:2]:
        assert graph.call(Push, "/musel/sim/push", Push.Request(alpha=x[0], pos_x=x[1], pos_y=x[2])).success
    refused = graph.call(Push, "/musel/sim/push", Push.Request(alpha=0.0, pos_x=5.0, pos_y=0.0))  # off the table
    assert not refused.success
    assert graph.call(AddExperiences, "/musel/learner/add_experiences", AddExperiences.Request(
        rows=len(raw), inputs=raw.ravel().tolist(), effects=np.zeros(2 * len(raw)).tolist())).success
    trained = graph.call(Train, "/musel/learner/train", Train.Request(rounds=2))

    def first(name, done):
        graph.spin_until(lambda: any(s.name == name and done(values_of(s)) for s in seen), timeout=10)
        return next(s for s in seen if s.name == name and done(values_of(s)))

    sim = first("/musel/sim", lambda v: v["requests_refused"] == "1")
    assert sim.level == DiagnosticStatus.WARN and sim.message.startswith(
        "refused /musel/sim/push: (pos_x, pos_y) = (5.0000, 0.0000) m is outside")
    # two pushes and the learner's describe_task
    assert values_of(sim)["requests_answered"] == "3" and values_of(sim)["executions"] == "2"
    assert values_of(sim)["task"] == "one_sphere" and values_of(sim)["state"] == "active"
    learner = first("/musel/learner", lambda v: v["rounds"] == "2")
    assert learner.level == DiagnosticStatus.OK and learner.message == "active"
    values = values_of(learner)
    assert values["requests_answered"] == "2" and values["samples"] == "20"
    assert values["family"] == trained.status.family and float(values["last_round_loss"]) == pytest.approx(
        trained.status.loss, rel=1e-3)
    assert reports_after(graph, {"/musel/sim"})["/musel/sim"].level == DiagnosticStatus.OK  # no news since


def test_a_negative_period_is_refused_at_start(ros_context):
    from sim_node.node import SimNode

    with pytest.raises(ValueError, match="diagnostics_period must be >= 0"):
        SimNode(context=ros_context, parameter_overrides=[Parameter("diagnostics_period", value=-1.0)])
