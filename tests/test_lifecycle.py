"""Managed nodes and their lifecycle manager (musel_ros.ros.lifecycle, musel_ros.ros.lifecycle_manager): the graph
comes up in dependency order and says so on a latched topic; a node refuses requests unless active and finishes
the one in flight when deactivated; a bad parameter fails configure with its line and the node keeps running; a
goal sent while the graph comes up waits instead of being rejected, a run paused midway goes on once resumed, and a
shutdown ends every node in reverse."""
import os
import re
import subprocess
import sys
import time

import numpy as np
from lifecycle_msgs.msg import Transition
from lifecycle_msgs.srv import ChangeState, GetState
from rclpy.executors import MultiThreadedExecutor
from rclpy.parameter import Parameter

from conftest import VENV_BIN, graph_domain
from musel_msgs.msg import GraphState
from musel_msgs.srv import GetGraphState, ManageGraph, Predict, Push, PushBatch
from musel_ros import names
from musel_ros.ros.diagnostics import values_of
from musel_ros.ros.lifecycle_manager import STATE_QOS
from rosutil import Graph

MANAGED = [Parameter("autostart", value=False)]
TIMEOUT = 60.0
PUSH = Push.Request(alpha=0.1, pos_x=0.6, pos_y=0.0)
PREDICT = Predict.Request(rows=1, inputs=[0.1, 0.6, 0.0])


def managed_graph(context, **learner):
    from learner_node.node import LearnerNode
    from musel_ros.ros.lifecycle_manager import LifecycleManager
    from selector_node.node import SelectorNode
    from sim_node.node import SimNode

    nodes = [SimNode(context=context, parameter_overrides=MANAGED),
             LearnerNode(context=context, parameter_overrides=MANAGED + [Parameter(k, value=v)
                                                                         for k, v in learner.items()]),
             SelectorNode(context=context, parameter_overrides=MANAGED)]
    manager = LifecycleManager(context=context)
    return Graph(context, *nodes, manager, executor=MultiThreadedExecutor(context=context)), nodes, manager


def test_the_manager_brings_the_graph_up_in_dependency_order_and_latches_its_state(ros_context):
    g, nodes, manager = managed_graph(ros_context)
    seen: list[GraphState] = []
    g.client_node.create_subscription(GraphState, names.GRAPH_STATE_TOPIC, seen.append, STATE_QOS)
    try:
        assert [n.lifecycle_state for n in nodes] == ["unconfigured"] * 3  # autostart false: nothing serves
        g.spin_until(lambda: seen and seen[-1].state in (GraphState.ACTIVE, GraphState.FAILED), TIMEOUT)
        assert seen[-1].active and seen[-1].nodes == ["/musel/sim", "/musel/learner", "/musel/selector"]
        assert [n.lifecycle_state for n in nodes] == ["active"] * 3
        # Each node left unconfigured only once the one before it was active.
        for state in seen:
            for before, after in zip(state.node_states, state.node_states[1:]):
                assert after in ("unknown", "unconfigured") or before == "active", state
        assert any(s.state == GraphState.COMING_UP for s in seen)
        # A subscriber that comes later gets the state (latched), and the service answers the same.
        late: list[GraphState] = []
        g.client_node.create_subscription(GraphState, names.GRAPH_STATE_TOPIC, late.append, STATE_QOS)
        g.spin_until(lambda: late)
        answer = g.call(GetGraphState, names.GET_GRAPH_STATE_SERVICE, GetGraphState.Request())
        assert late[-1].state == answer.state.state == GraphState.ACTIVE
        assert list(answer.state.node_states) == ["active"] * 3
        assert g.call(Push, names.PUSH_SERVICE, PUSH).success
        served = g.call(Predict, names.PREDICT_SERVICE, PREDICT)  # the model answers (it has no data yet)
        assert not served.success and "no training data" in served.message

        # Pause: every node inactive (in reverse), each refusing with its state; resume: serving again.
        paused = g.call(ManageGraph, names.MANAGE_GRAPH_SERVICE, ManageGraph.Request(
            command=ManageGraph.Request.PAUSE), TIMEOUT)
        assert paused.success and paused.state.state == GraphState.INACTIVE
        refused = g.call(Predict, names.PREDICT_SERVICE, PREDICT)
        assert not refused.success and refused.message.startswith(names.UNAVAILABLE)
        assert "/musel/learner is inactive" in refused.message
        assert "/musel/sim is inactive" in g.call(Push, names.PUSH_SERVICE, PUSH).message
        resumed = g.call(ManageGraph, names.MANAGE_GRAPH_SERVICE, ManageGraph.Request(
            command=ManageGraph.Request.RESUME), TIMEOUT)
        assert resumed.success and resumed.state.active
        assert g.call(Push, names.PUSH_SERVICE, PUSH).success
        bad = g.call(ManageGraph, names.MANAGE_GRAPH_SERVICE, ManageGraph.Request(command=9))
        assert not bad.success and "unknown command 9" in bad.message
    finally:
        g.close()


def test_a_bad_parameter_fails_configure_with_its_line_and_the_graph_says_which_node(ros_context):
    g, nodes, manager = managed_graph(ros_context, model="gaussian_process")
    try:
        g.spin_until(lambda: manager.state.state in (GraphState.ACTIVE, GraphState.FAILED), TIMEOUT)
        assert manager.state.state == GraphState.FAILED
        assert "/musel/learner failed to leave unconfigured" in manager.state.message
        learner = nodes[1]
        assert learner.lifecycle_state == "unconfigured" and "model" in learner.failure
        status = learner.diagnostics.status()
        assert "configure failed" in values_of(status)["state"] and "gaussian_process" in values_of(status)["state"]
        assert [n.lifecycle_state for n in nodes] == ["active", "unconfigured", "unconfigured"]  # stopped there
        # The node keeps running: its lifecycle services answer.
        state = g.call(GetState, "/musel/learner/get_state", GetState.Request())
        assert state.current_state.label == "unconfigured"
    finally:
        g.close()


def test_deactivate_lets_the_request_in_flight_finish_then_refuses(ros_context):
    from sim_node.node import SimNode

    sim = SimNode(context=ros_context, parameter_overrides=MANAGED)
    began, ended = [], []  # the batch's callback started; (when, the sim's state) as it returns
    serve_batch = sim.on_push_batch
    sim.on_push_batch = lambda request, response: (began.append(True), serve_batch(request, response),
                                                   ended.append((time.monotonic(), sim.lifecycle_state)))
    g = Graph(ros_context, sim, executor=MultiThreadedExecutor(context=ros_context))
    try:
        assert not g.client_node.create_client(Push, names.PUSH_SERVICE).wait_for_service(timeout_sec=0.5)
        for transition in (Transition.TRANSITION_CONFIGURE, Transition.TRANSITION_ACTIVATE):
            assert g.call(ChangeState, "/musel/sim/change_state",
                          ChangeState.Request(transition=Transition(id=transition))).success
        rows = 40  # about 15 ms each: the batch is still in flight when the deactivate arrives
        batch = g.client_node.create_client(PushBatch, names.PUSH_BATCH_SERVICE)
        change = g.client_node.create_client(ChangeState, "/musel/sim/change_state")
        assert batch.wait_for_service(timeout_sec=10) and change.wait_for_service(timeout_sec=10)
        pending = batch.call_async(PushBatch.Request(rows=rows, inputs=np.tile([0.1, 0.6, 0.0], rows).tolist()))
        g.spin_until(lambda: began, TIMEOUT)  # an executor thread is pushing the batch
        asked = time.monotonic()
        deactivated = change.call_async(ChangeState.Request(transition=Transition(
            id=Transition.TRANSITION_DEACTIVATE)))
        g.spin_until(lambda: pending.done() and deactivated.done(), TIMEOUT)
        assert pending.result().success and len(pending.result().settled) == rows  # finished, all of it
        (batch_end, state_then), = ended
        assert asked < batch_end and state_then == "active"  # asked to deactivate mid-batch, it finished first
        assert deactivated.result().success and sim.lifecycle_state == "inactive"
        after = g.call(Push, names.PUSH_SERVICE, PUSH)
        assert not after.success and "/musel/sim is inactive" in after.message
        # A transition the state does not have is refused, and the node goes on.
        wrong = change.call_async(ChangeState.Request(transition=Transition(id=Transition.TRANSITION_CONFIGURE)))
        g.spin_until(wrong.done, TIMEOUT)  # (the client that sent the deactivate: no second discovery)
        assert not wrong.result().success and sim.lifecycle_state == "inactive"
    finally:
        g.close()


GOAL_AT_ONCE = r"""
import sys, time
import rclpy
from rclpy.action import ActionClient
from musel_msgs.action import RunExperiment
rclpy.init()
node = rclpy.create_node("early_client")
action = ActionClient(node, RunExperiment, "/musel/run_experiment")
action.wait_for_server()  # the goal goes out as soon as the action appears, the graph still coming up
sent = action.send_goal_async(RunExperiment.Goal(run_id="early", n_iter=120, grid=[2, 3, 3], eval_every=60))
rclpy.spin_until_future_complete(node, sent)
if not sent.result().accepted:
    print("rejected"); sys.exit(1)
result = sent.result().get_result_async()
rclpy.spin_until_future_complete(node, result)
print("completed" if result.result().result.completed else "failed: " + result.result().result.message)
"""


def test_a_goal_sent_while_the_graph_comes_up_waits_a_pause_holds_it_and_a_shutdown_ends_every_node(tmp_path):
    env = {**os.environ, "ROS_DOMAIN_ID": graph_domain()}
    managed = ["--ros-args", "-p", "autostart:=false"]
    commands = [["sim_node", *managed], ["learner_node", *managed], ["selector_node", *managed],
                ["experiment_node", *managed, "-p", f"runs_dir:={tmp_path / 'runs'}"],
                ["lifecycle_manager", "--ros-args", "-p", "node_names:=[sim,learner,selector,experiment]"]]
    logs = [open(tmp_path / f"{c[0]}.log", "w") for c in commands]
    processes = [subprocess.Popen([str(VENV_BIN / c[0]), *c[1:]], env=env, stdout=log, stderr=subprocess.STDOUT)
                 for c, log in zip(commands, logs)]
    try:
        goal = subprocess.Popen([sys.executable, "-c", GOAL_AT_ONCE], env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        # Paused mid-run and resumed: the run waits for the graph (reconnect) and goes on to its end.
        deadline = time.monotonic() + 240
        while "goal accepted" not in (tmp_path / "experiment_node.log").read_text():
            assert goal.poll() is None and time.monotonic() < deadline, "the goal was not accepted"
            time.sleep(0.2)
        time.sleep(2)
        for command in ("pause", "resume"):
            done = subprocess.run([str(VENV_BIN / "musel-graph"), command], env=env, capture_output=True,
                                  text=True, timeout=60)
            assert done.returncode == 0, done.stdout + done.stderr
            time.sleep(2)
        out, err = goal.communicate(timeout=240)
        assert out.strip() == "completed", out + err
        state = subprocess.run([str(VENV_BIN / "musel-graph"), "state"], env=env, capture_output=True, text=True,
                               timeout=60)
        assert state.returncode == 0 and state.stdout.startswith("graph active"), state.stdout + state.stderr
        down = subprocess.run([str(VENV_BIN / "musel-graph"), "shutdown"], env=env, capture_output=True, text=True,
                              timeout=60)
        assert down.returncode == 0 and "graph finalized" in down.stdout, down.stdout + down.stderr
        # Each managed node ends by itself once shut down (exit 0); the manager stays, reporting the graph down.
        for process in processes[:-1]:
            assert process.wait(timeout=20) == 0
        assert processes[-1].poll() is None
    finally:
        for process in processes:
            if process.poll() is None:
                process.terminate()
                process.wait(timeout=20)
        for log in logs:
            log.close()
    text = (tmp_path / "experiment_node.log").read_text()
    assert "a goal waits for this node to be active" in text  # it came while the graph was coming up
    assert text.index("a goal waits") < text.index("active: serving") < text.index("goal accepted")
    assert "goal rejected" not in text
    assert "reconnected, state rebuilt from the log" in text  # the pause was mid-run, and the run went on
    # Down in reverse: experiment, selector, learner, sim (the log stamps of their last lines).
    ends = [float(re.search(r"\[(\d+\.\d+)\] \[musel\.\w+\]: shut down: the node ends",
                            (tmp_path / f"{c[0]}.log").read_text()).group(1)) for c in commands[:-1]]
    assert ends == sorted(ends, reverse=True)
