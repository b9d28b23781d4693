"""experiment_node: musel-run as a ROS 2 action, so that a supervisor (a behaviour tree, a state machine, a test
bench, `ros2 action send_goal`) starts an exploration phase, watches it and cancels it.

Serves /musel/run_experiment (musel_msgs/action/RunExperiment). A goal is one run on the graph, carried out as
`musel-run` carries it out (musel_ros.orchestrator.run_graph and musel_ros.run.execute: the same folder, log,
lease, reconnects), so the same seed gives bitwise the experiences of musel-run on the graph.

- Goals are checked before they are accepted: one that RunConfig refuses is rejected with the one line musel-run
  gives, and so is one sent while a run holds the graph (this node's own, or another's lease: the holder is named).
  A rejected goal's reason goes to the node's log, and so to /rosout (rclpy actions carry no rejection reason).
- Feedback: iteration, samples, the last test RMSE, iterations per second and ETA, after an iteration at most every
  `feedback_period` seconds, and after every evaluation.
- Cancel: the run stops after its current iteration, as on Ctrl-C, with a complete log; the result says so and a
  goal with `resume` (or musel-run --resume) continues it.
- One run at a time; the goal's run uses a client node of its own (/musel/experiment_run), so this node keeps
  answering goals and cancels while it runs. SIGTERM or SIGINT stops a run the same way, then the node ends.
"""
from __future__ import annotations

import math
import threading
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor, SingleThreadedExecutor

from musel_msgs.action import RunExperiment
from musel_msgs.srv import Lease
from musel_ros import names
from musel_ros.orchestrator import CALL_TIMEOUT_S, RESUME_OVERRIDES, WAIT_TIMEOUT_S, given, recorded_run, run_graph
from musel_ros.records import EvaluationRecord, IterationRecord
from musel_ros.ros.calls import Unanswered, ask_async, sleep
from musel_ros.ros.convert import RecordCodec
from musel_ros.ros.diagnostics import Diagnostics
from musel_ros.ros.lifecycle import ACTIVE, ManagedNode
from musel_ros.ros.node_support import (declare_parameters_of, end_process, read_settings,
                                        refuse_undeclared_parameters, run_node)
from musel_ros.run.backend import Stoppable
from musel_ros.run.config import RunConfig
from musel_ros.run.execute import EXIT_DONE, EXIT_INTERRUPTED, RunOptions, outcome
from musel_ros.settings import setting

GOAL_FIELDS = ("task", "strategy", "seed", "n_iter", "m_init", "m_cand", "k", "eval_every", "grid", "holdout",
               "stop_rule", "stop_window", "stop_threshold", "execution_retries", "max_failure_share", "unsettled",
               "budget_executions", "budget_s", "settings")
CLIENT = "experiment_node"  # who holds the lease, in the line a refused run sees
STOP_WAIT_S = 1.5  # [s] a SIGTERM waits this long for the run to close its log before the process ends
ACTIVE_POLL_S = 0.1  # [s] how often a goal that waits for the graph looks again


@dataclass(frozen=True)
class ExperimentSettings:
    """The experiment node's ROS parameters."""

    runs_dir: str = setting("runs", "where run folders are created (relative: to the node's working directory)")
    call_timeout: float = setting(CALL_TIMEOUT_S, "seconds per service call of a run")
    wait_timeout: float = setting(WAIT_TIMEOUT_S, "seconds a run waits for the graph's services, and a goal for "
                                                  "the graph to come up (this node active, the learner serving)")
    max_reconnects: int = setting(RunOptions.max_reconnects, "times a run waits for a node that went away, "
                                                             "rebuilds the state from its log and goes on")
    reconnect_timeout: float = setting(RunOptions.reconnect_timeout, "seconds to wait for the graph to come back")
    feedback_period: float = setting(0.25, "least seconds between two feedback messages (evaluations: always)")


class GoalRefused(ValueError):
    """A goal that cannot run; the message is the one line that says why."""


def goal_run(goal) -> tuple[RunConfig, Path | None, int, str | None]:
    """(the run's configuration, the folder it resumes or None, sims, run_id or None) of a goal; GoalRefused with
    musel-run's line when RunConfig, or the resumed folder, refuses it."""
    if goal.sims < 1:
        raise GoalRefused(f"sims must be at least 1, got {goal.sims}")
    resume = Path(goal.resume) if goal.resume else None
    values = {name: getattr(goal, name) for name in GOAL_FIELDS}
    values["grid"], values["settings"] = [int(n) for n in values["grid"]], list(values["settings"])
    try:
        if resume is not None:
            raised = given(values, RESUME_OVERRIDES)  # a budget raised, the stopping rule changed
            values, mode = recorded_run(resume)
            values.update(raised)
            if mode != "graph":
                raise GoalRefused(f"{resume} is an {mode} run: resume it with musel-run --resume {resume}")
        return RunConfig.from_values(values), resume, goal.sims, goal.run_id or None
    except GoalRefused:
        raise
    except (ValueError, TypeError) as exc:
        raise GoalRefused(str(exc)) from None


class Progress:
    """Turns a run's records into feedback: iteration, samples, the last RMSE, rate and ETA (at most every
    `period` seconds after an iteration; after every evaluation)."""

    def __init__(self, goal_handle, n_iter: int, period: float, clock=time.monotonic):
        self.goal_handle, self.n_iter, self.period, self.clock = goal_handle, n_iter, period, clock
        self.writer = None
        self.rmse, self.measure = math.nan, ""
        self.first: tuple[int, float] | None = None  # (iteration, time) of the first iteration of this goal
        self.sent_at = -math.inf

    def watch(self, writer) -> None:
        self.writer = writer
        writer.observers.append(self)

    def __call__(self, record) -> None:
        if isinstance(record, EvaluationRecord):
            self.rmse, self.measure = record.rmse, record.measure
            self._send(record.iteration)
        elif isinstance(record, IterationRecord):
            now = self.clock()
            if self.first is None:
                self.first = (record.iteration, now)
            if now - self.sent_at >= self.period or record.iteration == self.n_iter:
                self._send(record.iteration)

    def _send(self, iteration: int) -> None:
        now = self.clock()
        rate = math.nan
        if self.first is not None and now > self.first[1] and iteration > self.first[0]:
            rate = (iteration - self.first[0]) / (now - self.first[1])
        eta = (self.n_iter - iteration) / rate if rate > 0 else math.nan
        self.goal_handle.publish_feedback(RunExperiment.Feedback(
            iteration=iteration, n_iter=self.n_iter, samples=self.writer.experiences if self.writer else 0,
            rmse=self.rmse, measure=self.measure, iterations_per_second=rate, eta_s=eta))
        self.sent_at = now


class ExperimentNode(ManagedNode):
    """A managed node (musel_ros.ros.lifecycle): configure reads the settings; goals are accepted only while it is
    active, and a goal that arrives before (the graph coming up) waits up to wait_timeout. Its lifecycle manager
    activates it last, once the rest of the graph serves."""

    def __init__(self, context=None):
        super().__init__(names.EXPERIMENT_NODE, context=context)
        declare_parameters_of(self, ExperimentSettings)
        self.settings = None
        self._active: str | None = None  # the goal that holds this node, as a line for refusals
        self.diagnostics = Diagnostics(self, state=lambda: f"{self.describe_state()}, running {self._active}"
                                       if self._active else self.describe_state())
        refuse_undeclared_parameters(self)
        self._lock = threading.Lock()
        self._stopping = threading.Event()  # the node is going down: stop the run
        self._idle = threading.Event()
        self._idle.set()
        self._lease = self.create_client(Lease, names.ACQUIRE_GRAPH_SERVICE,
                                         callback_group=MutuallyExclusiveCallbackGroup())
        self._release = self.create_client(Lease, names.RELEASE_GRAPH_SERVICE,
                                           callback_group=MutuallyExclusiveCallbackGroup())
        self._probe_timers = ReentrantCallbackGroup()  # a probe's call timeouts, whatever else the node runs
        self._server = ActionServer(self, RunExperiment, names.RUN_EXPERIMENT_ACTION, execute_callback=self._execute,
                                    goal_callback=self._on_goal, cancel_callback=lambda _: CancelResponse.ACCEPT,
                                    callback_group=ReentrantCallbackGroup())
        if self.autostart:
            self.bring_up()

    def configure(self):
        self.settings = read_settings(self, ExperimentSettings)

    def _refuse(self, reason: str) -> GoalResponse:
        self.get_logger().error(f"goal rejected: {reason}")
        return GoalResponse.REJECT

    async def _on_goal(self, goal) -> GoalResponse:
        if not await self._until_active():
            return self._refuse(f"{self.get_fully_qualified_name()} is {self.lifecycle_state}, not active, after "
                                f"{self._wait_timeout():g} s (wait_timeout)")
        try:
            config, resume, _, run_id = goal_run(goal)
        except GoalRefused as exc:
            return self._refuse(str(exc))
        what = f"resume of {resume}" if resume else f"{config.task} {config.strategy} seed {config.seed}"
        with self._lock:
            if self._active is not None:
                return self._refuse(f"the graph is in use by {self._active}; wait for that run to end")
            self._active = f"{CLIENT} goal ({what})"
            self._idle.clear()
        try:
            holder = await self._lease_holder()
        except Exception as exc:  # the learner refused or failed the probe in an unexpected way
            holder = f"the graph's lease could not be checked: {exc}"
        if holder:
            self._free()
            return self._refuse(holder)
        self.get_logger().info(f"goal accepted: {what}")
        return GoalResponse.ACCEPT

    def _wait_timeout(self) -> float:
        return self.get_parameter("wait_timeout").value

    async def _until_active(self) -> bool:
        """Whether this node is active, waiting up to wait_timeout (a goal sent while the graph comes up)."""
        deadline = time.monotonic() + self._wait_timeout()
        if self.lifecycle_state != ACTIVE:
            self.get_logger().info(f"a goal waits for this node to be active (it is {self.lifecycle_state})")
        while self.lifecycle_state != ACTIVE:
            if time.monotonic() > deadline or not self.context.ok():
                return False
            await sleep(self, ACTIVE_POLL_S, self._probe_timers)
        return True

    async def _lease_holder(self) -> str:
        """'' when the graph's lease is free (probed by taking and giving it back), else why a run cannot have it.
        A run of another process that takes the lease between this probe and the run's own acquire is refused
        by the lease then, and the goal aborts with that line."""
        probe = Lease.Request(run_id=f"probe-{uuid.uuid4().hex}", holder=f"{CLIENT} (checking a goal)")
        # Asked again while unanswered (calls.ask_async): taking and giving back one run id is idempotent.
        # An unmanaged graph started together: the learner may come up after this node (wait_timeout, as a run).
        timeout, discovery = self.settings.call_timeout, self.settings.wait_timeout
        deadline = time.monotonic() + discovery
        try:
            answer = await ask_async(self, self._lease, probe, timeout, self._probe_timers,
                                     discovery_timeout=discovery)
            while not answer.success and answer.message.startswith(names.UNAVAILABLE) and \
                    time.monotonic() < deadline:  # a managed learner not active yet
                await sleep(self, ACTIVE_POLL_S, self._probe_timers)
                answer = await ask_async(self, self._lease, probe, timeout, self._probe_timers)
            if not answer.success:
                return answer.message
            await ask_async(self, self._release, probe, timeout, self._probe_timers, discovery_timeout=discovery)
        except Unanswered as exc:
            return str(exc) if exc.discovered else f"no learner on the graph ({exc})"
        return ""

    def _free(self) -> None:
        with self._lock:
            self._active = None
            self._idle.set()

    def _execute(self, goal_handle):
        """One goal: the run on a client node of its own, then the result (succeeded, canceled or aborted)."""
        try:
            return self._run(goal_handle)
        finally:
            self._free()

    def _run(self, goal_handle):
        config, resume, sims, run_id = goal_run(goal_handle.request)
        lines: list[str] = []
        progress = Progress(goal_handle, config.n_iter, self.settings.feedback_period)

        def report(line: str) -> None:
            lines.append(line)
            self.get_logger().info(line)

        options = RunOptions(runs_dir=Path(self.settings.runs_dir), run_id=run_id, resume=resume,
                             max_reconnects=self.settings.max_reconnects,
                             reconnect_timeout=self.settings.reconnect_timeout, progress=False, report=report,
                             watch=progress.watch, client=CLIENT,
                             command=[names.RUN_EXPERIMENT_ACTION, *goal_summary(goal_handle.request)])
        node = rclpy.create_node(names.EXPERIMENT_RUN_NODE, namespace=names.NAMESPACE, context=self.context)
        executor = SingleThreadedExecutor(context=self.context)
        executor.add_node(node)
        try:
            status = run_graph(node, executor, config, RecordCodec(), options, call_timeout=self.settings.call_timeout,
                               wait_timeout=self.settings.wait_timeout, sims=sims,
                               wrap=lambda backend: Stoppable(backend, lambda: goal_handle.is_cancel_requested
                                                              or self._stopping.is_set()))
        except Exception as exc:  # the context went down under the run (SIGTERM): its log is closed by now
            status, lines = 1, [*lines, f"error: {type(exc).__name__}: {exc}"]
        finally:
            executor.shutdown(timeout_sec=0)
            node.destroy_node()
        result = self._result(progress.writer, status, lines)
        if status == EXIT_INTERRUPTED and goal_handle.is_cancel_requested:
            goal_handle.canceled()
        elif status == EXIT_DONE:
            goal_handle.succeed()
        else:
            goal_handle.abort()
        return result

    def _result(self, writer, status: int, lines: list[str]) -> RunExperiment.Result:
        folder = writer.folder if writer is not None else None
        summary = (folder.summary() if folder is not None else None) or {}
        experiences = int(summary.get("experiences", 0))
        final = float(summary.get("final_rmse", math.nan))
        if status == EXIT_DONE:
            message = outcome(status, experiences, summary.get("final", "RMSE not measured"),
                              summary.get("failed_executions", 0))
        elif status == EXIT_INTERRUPTED:
            message = (f"stopped after {experiences} experiences; the log is complete: resume with a goal "
                       f"resume: {folder.path.resolve()} (or musel-run --resume)" if folder is not None
                       else "stopped before the run started")
        else:
            message = next((line for line in reversed(lines) if line.startswith("error")), "failed")
        self.get_logger().info(message)
        return RunExperiment.Result(run_folder=str(folder.path.resolve()) if folder is not None else "",
                                    experiences=experiences, final_rmse=final, completed=status == EXIT_DONE,
                                    message=message, measure=str(summary.get("measure", "")),
                                    ended_by=str(summary.get("ended_by", "")))

    def destroy_node(self):
        """Going down (SIGTERM, SIGINT): a run in progress stops after its iteration and closes its log first."""
        self._stopping.set()
        self._idle.wait(STOP_WAIT_S)
        super().destroy_node()


def goal_summary(goal) -> list[str]:
    """The goal as NAME=VALUE words, for the run's config.yaml (`command`)."""
    words = []
    for name in (*GOAL_FIELDS, "sims", "run_id", "resume"):
        value = getattr(goal, name)
        words.append(f"{name}={value if isinstance(value, (str, int, float)) else list(value)}")
    return words


def main(args=None):
    # The end bound leaves the run its STOP_WAIT_S to close its log (the node still ends within 2 s of a SIGTERM).
    end_process(run_node(ExperimentNode, executor_factory=lambda: MultiThreadedExecutor(num_threads=4), args=args,
                         end_within_s=STOP_WAIT_S + 0.3))


if __name__ == "__main__":
    main()
