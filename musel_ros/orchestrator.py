"""musel-run: run Algorithm 1 on the live node graph (default) or in-process (--in-process), and record it.

Writes runs/<run_id>/: config.yaml (the full resolved configuration, written before the first push),
experiences.mcap (every experience, evaluation, training round and LP snapshot, in the ROS 2 MCAP layout),
metrics.csv (RMSE per evaluation), rmse.png, and summary.yaml. Ctrl-C stops after the current step and leaves a
complete, readable log. Bad options, a missing node or a refused call end with one line on stderr and status 1 or 2.
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import os
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

from musel_ros import grid as test_grids  # noqa: E402
from musel_ros.loop import (InProcessBackend, ReplayMismatch, RunConfig, ServiceError,  # noqa: E402
                            logged_iterations, replay, run_loop)
from musel_ros.mcap_log import ExperienceLog, next_log_segment, read_run_experiences  # noqa: E402
from musel_ros.model import ModelConfig  # noqa: E402
from musel_ros.run_records import EvaluationRecord, LearningProgressRecord  # noqa: E402
from musel_ros.selection import LearningProgressConfig  # noqa: E402
from musel_ros.settings import describe, to_dict  # noqa: E402

EXIT_FAILED, EXIT_USAGE, EXIT_INTERRUPTED = 1, 2, 130
RECONNECT_PAUSE = 1.0  # [s] between attempts to rebuild the state in a graph that is coming back
NODE_NAMES = ("/musel/sim", "/musel/learner", "/musel/selector")


class OneLineParser(argparse.ArgumentParser):
    """argparse, but a usage error is one line: 'musel-run: error: ...'."""

    def error(self, message):
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="musel-run", description=__doc__.splitlines()[0],
                           formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    docs = describe(RunConfig)
    for field in dataclasses.fields(RunConfig):
        flag = "--" + field.name.replace("_", "-")
        if isinstance(field.default, tuple):
            parser.add_argument(flag, type=int, nargs=3, metavar=("ALPHA", "X", "Y"), help=docs[field.name])
        else:
            parser.add_argument(flag, type=type(field.default), default=field.default, help=docs[field.name])
    parser.add_argument("--in-process", action="store_true",
                        help="run the musel_ros core in this process instead of calling the node graph")
    parser.add_argument("--resume", type=Path, metavar="RUN_DIR",
                        help="continue a stopped run with its recorded settings (other run options are ignored)")
    parser.add_argument("--runs-dir", type=Path, default=Path("runs"), help="where run folders are created")
    parser.add_argument("--run-id", help="name of the run folder (default: time-task-strategy-seed)")
    parser.add_argument("--wait-timeout", type=float, default=30.0, help="seconds to wait for the graph's services")
    parser.add_argument("--call-timeout", type=float, default=60.0, help="seconds per service call")
    parser.add_argument("--max-reconnects", type=int, default=3,
                        help="times a run waits for a node that went away, rebuilds the state and goes on")
    parser.add_argument("--reconnect-timeout", type=float, default=120.0,
                        help="seconds to wait for the graph to come back after a node went away")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--torch-threads", type=int, default=1,
                        help="torch CPU threads of the in-process model (the learner node's default is also 1)")
    return parser


class RunWriter:
    """The loop's sink: every record into the MCAP log (and the live topic), evaluations into metrics.csv."""

    METRICS = ("iteration", "n_train", "n_test", "rmse", "rmse_dx", "rmse_dy", "elapsed_s")

    def __init__(self, run_dir: Path, config: dict, lp_log_every: int = 1, resumed: bool = False):
        """resumed: continue a run folder: the log goes to the next segment, metrics.csv is appended to."""
        from musel_ros import records  # needs the built interfaces; imported here so --help stays fast

        self._to_message = records.to_message
        self.run_dir, self.started = run_dir, time.monotonic()
        self.log = ExperienceLog(next_log_segment(run_dir), config)
        self.metrics_path = run_dir / "metrics.csv"
        self.evaluations: list[EvaluationRecord] = []
        if resumed and self.metrics_path.exists():
            with open(self.metrics_path) as f:
                self.evaluations = [EvaluationRecord(int(r["iteration"]), int(r["n_train"]), int(r["n_test"]),
                                                     float(r["rmse"]), [float(r["rmse_dx"]), float(r["rmse_dy"])])
                                    for r in csv.DictReader(f)]
        else:
            with open(self.metrics_path, "w", newline="") as f:
                csv.writer(f).writerow(self.METRICS)
        self.publish = None  # set by the graph mode: live /musel/experience
        self.experiences = 0
        self.lp_log_every = lp_log_every

    def __call__(self, record):
        if isinstance(record, LearningProgressRecord) and record.round % self.lp_log_every:
            return
        topic, message = self._to_message(record)
        self.log.write(topic, message)
        if topic.endswith("/experience"):
            self.experiences += 1
            if self.publish is not None:
                self.publish(message)
        if isinstance(record, EvaluationRecord):
            self.evaluations.append(record)
            with open(self.metrics_path, "a", newline="") as f:
                csv.writer(f).writerow([record.iteration, record.n_train, record.n_test, record.rmse,
                                        *record.rmse_per_output, round(time.monotonic() - self.started, 3)])
            self.log.flush()

    def close(self):
        self.log.close()
        if self.evaluations:
            fig, ax = plt.subplots(figsize=(6, 4))
            ax.plot([e.iteration for e in self.evaluations], [1e3 * e.rmse for e in self.evaluations], "o-")
            ax.set_xlabel("iteration")
            ax.set_ylabel("test RMSE [mm]")
            ax.set_title(self.run_dir.name, fontsize=9)
            ax.grid(alpha=0.3)
            fig.tight_layout()
            fig.savefig(self.run_dir / "rmse.png", dpi=110)
            plt.close(fig)


def fetch_node_parameters(node, executor, timeout: float) -> dict:
    """Every parameter of the graph's nodes, read through their parameter services (the record of a run)."""
    from rcl_interfaces.srv import GetParameters, ListParameters
    from rclpy.parameter import parameter_value_to_python

    from musel_ros.ros_util import wait_for_future

    result = {}
    for name in NODE_NAMES:
        values = {}
        listing = node.create_client(ListParameters, f"{name}/list_parameters")
        getter = node.create_client(GetParameters, f"{name}/get_parameters")
        future = listing.call_async(ListParameters.Request())
        if wait_for_future(executor, future, timeout):
            names = sorted(future.result().result.names)
            future = getter.call_async(GetParameters.Request(names=names))
            if wait_for_future(executor, future, timeout):
                values = {n: parameter_value_to_python(v) for n, v in zip(names, future.result().values)}
        node.destroy_client(listing)
        node.destroy_client(getter)
        result[name] = values
    return result


def default_run_id(config: RunConfig) -> str:
    return f"{time.strftime('%Y%m%d-%H%M%S')}-{config.task}-{config.strategy}-s{config.seed}"


def new_run_dir(runs_dir: Path, run_id: str) -> Path:
    run_dir, n = runs_dir / run_id, 1
    while run_dir.exists():
        n += 1
        run_dir = runs_dir / f"{run_id}-{n}"
    run_dir.mkdir(parents=True)
    return run_dir


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    fields = {f.name for f in dataclasses.fields(RunConfig)}
    values = {k: v for k, v in vars(args).items() if k in fields and v is not None}
    if args.resume is not None:
        try:
            recorded = yaml.safe_load((args.resume / "config.yaml").read_text())
            values, args.in_process = recorded["run"], recorded["mode"] == "in-process"
        except (OSError, yaml.YAMLError, KeyError, TypeError) as exc:
            parser.error(f"cannot resume {args.resume}: no readable config.yaml of a run ({exc})")
    try:
        config = RunConfig(**{k: tuple(v) if isinstance(v, list) else v for k, v in values.items()})
    except ValueError as exc:
        parser.error(str(exc))
    world = config.world_config()
    grid = test_grids.load_or_create(world, config.grid or None, workers=config.grid_workers,
                                     progress=not args.no_progress)
    record = {"run": to_dict(config), "mode": "in-process" if args.in_process else "graph",
              "world": to_dict(world), "world_hash": world.config_hash(), "test_grid": str(grid.path),
              "test_points": len(grid.inputs), "command": sys.argv, "started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    if args.in_process:
        import torch

        # One thread, as learner_node uses: the thread count changes the last bits of training, and more threads
        # than free cores slow a round down by 100x (measured with two runs on two cores).
        torch.set_num_threads(args.torch_threads)
        record["torch_threads"] = args.torch_threads
        return run(args, config, grid, record, None)
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    # Keep Python's SIGINT -> KeyboardInterrupt, so Ctrl-C finishes the log instead of killing the context.
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = rclpy.create_node("orchestrator", namespace="musel")
        executor = rclpy.executors.SingleThreadedExecutor()
        executor.add_node(node)
        return run(args, config, grid, record, (node, executor))
    finally:
        rclpy.try_shutdown()


def run(args, config: RunConfig, grid, record: dict, graph) -> int:
    """Connect the backend, write the configuration, run the loop, and close everything whatever happens."""
    backend = writer = None
    status, n_experiences, run_dir = 0, 0, None
    try:
        if graph is None:
            record.update(model=to_dict(ModelConfig()), learning_progress=to_dict(LearningProgressConfig()))
        else:
            from musel_ros.ros_backend import GraphBackend

            node, executor = graph
            try:
                backend = GraphBackend(node, executor, args.call_timeout, args.wait_timeout,
                                       on_snapshot=lambda r: writer(r) if writer else None)
            except ServiceError as exc:
                print(f"musel-run: error: {exc}", file=sys.stderr)
                return EXIT_FAILED
            if backend.description.config_hash != record["world_hash"]:
                print(f"musel-run: error: sim_node runs world configuration {backend.description.config_hash}, "
                      f"this run expects {record['world_hash']} (task {config.task}, arm_mode {config.arm_mode}); "
                      "start sim_node with the same settings", file=sys.stderr)
                return EXIT_FAILED
            record["nodes"] = fetch_node_parameters(node, executor, args.call_timeout)
        if graph is None:
            backend = InProcessBackend(config.world_config())
        resumption = None
        if args.resume is not None:
            run_dir = args.resume
            logged = logged_iterations(read_run_experiences(run_dir), config.m_init, config.k)
            if not logged:
                print(f"musel-run: error: {run_dir} holds no complete experience to resume from", file=sys.stderr)
                return EXIT_FAILED
            resumption = replay(backend, config, logged, progress=not args.no_progress)
            record["resumed"] = record.pop("started")
            (run_dir / f"config-resumed-{resumption.iteration}.yaml").write_text(yaml.safe_dump(record))
        else:
            run_dir = new_run_dir(args.runs_dir, args.run_id or default_run_id(config))
            (run_dir / "config.yaml").write_text(yaml.safe_dump(record, sort_keys=False))
        writer = RunWriter(run_dir, record, config.lp_log_every, resumed=resumption is not None)
        if resumption is not None:
            writer.experiences = resumption.experiences
        if graph is None:
            backend.sink = writer
        else:
            writer.publish = backend.publish
        what = f"resumed after iteration {resumption.iteration}" if resumption else f"{config.n_iter} iterations"
        print(f"musel-run: {record['mode']} run {run_dir.name}, {what}, test grid of {len(grid.inputs)} points",
              file=sys.stderr)
        reconnects = 0
        while True:
            try:
                n_experiences = run_loop(backend, config, grid, writer, progress=not args.no_progress,
                                         resume=resumption)
                break
            except ServiceError as exc:  # a node of the graph went away: wait for it, rebuild the state, go on
                if not exc.unavailable or reconnects >= args.max_reconnects:
                    raise
                reconnects += 1
                print(f"musel-run: {exc}; waiting up to {args.reconnect_timeout:g} s for the graph "
                      f"(reconnect {reconnects} of {args.max_reconnects})", file=sys.stderr)
                writer.log.flush()
                logged = logged_iterations(read_run_experiences(run_dir), config.m_init, config.k)
                resumption = rebuild(backend, config, logged, args)
                where = f"after iteration {resumption.iteration}" if resumption else "from the start"
                print(f"musel-run: reconnected, state rebuilt from the log; continuing {where}", file=sys.stderr)
    except KeyboardInterrupt:
        status = EXIT_INTERRUPTED
    except (ServiceError, ReplayMismatch) as exc:  # one line; the log is still closed below
        print(f"musel-run: error: {exc}", file=sys.stderr)
        status = EXIT_FAILED
    finally:
        if writer is not None:
            n_experiences = writer.experiences
            writer.close()
        if graph is None and backend is not None:
            backend.close()
    if run_dir is not None:
        final = writer.evaluations[-1].rmse if writer and writer.evaluations else float("nan")
        summary = {"experiences": n_experiences, "completed": status == 0, "final_rmse": final,
                   "evaluations": len(writer.evaluations) if writer else 0}
        (run_dir / "summary.yaml").write_text(yaml.safe_dump(summary, sort_keys=False))
        word = "stopped" if status == EXIT_INTERRUPTED else ("failed" if status else "done")
        print(f"musel-run: {word} after {n_experiences} experiences, final RMSE {1e3 * final:.2f} mm; "
              f"results in {run_dir}")
    return status


def rebuild(backend, config: RunConfig, logged: dict, args):
    """After a node went away: wait for the graph, then replay the log into it, retrying while nodes are still
    coming up (a dead node can look available until DDS drops it), for at most --reconnect-timeout seconds."""
    deadline = time.monotonic() + args.reconnect_timeout
    while True:
        try:
            backend.wait_for_services(max(deadline - time.monotonic(), 0.0))
            return replay(backend, config, logged, progress=not args.no_progress) if logged else None
        except ServiceError as exc:
            if not exc.unavailable or time.monotonic() > deadline:
                raise
            time.sleep(RECONNECT_PAUSE)


def entry_point():
    sys.exit(main())


if __name__ == "__main__":
    entry_point()
