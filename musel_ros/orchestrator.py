"""musel-run: run Algorithm 1 on the live node graph (default) or in-process (--in-process), and record it.

Writes a run folder (musel_ros.run.folder): config.yaml (the full resolved configuration, written before the first
push), experiences.mcap (every experience, evaluation, training round and LP snapshot, in the ROS 2 MCAP layout),
metrics.csv (RMSE per evaluation), rmse.png, and summary.yaml. Ctrl-C stops after the current step and leaves a
complete, readable log. Bad options, a missing node or a refused call end with one line on stderr and status 1 or 2.

This module only parses options and builds one backend; the run itself is musel_ros.run.execute. Heavy modules
(torch, pybullet, rclpy) load only after the options are parsed, so --help and usage errors are quick.
"""
from __future__ import annotations

import argparse
import dataclasses
import signal
import sys
import time
from pathlib import Path

import yaml

from musel_ros import numerics, provenance
from musel_ros.command_line import OneLineParser
from musel_ros.names import NAMESPACE, ORCHESTRATOR_NODE
from musel_ros.run.config import RunConfig
from musel_ros.run.execute import EXIT_FAILED, EXIT_INTERRUPTED, RunOptions, execute, say
from musel_ros.run.folder import RunFolder
from musel_ros.run.task_refs import SERVED
from musel_ros.settings import describe, to_dict
from musel_ros.task import test_grid

CALL_TIMEOUT_S, WAIT_TIMEOUT_S = 60.0, 30.0  # per service call; for the graph's services to appear
RESUME_OVERRIDES = ("budget_executions", "budget_s", "stop_rule", "stop_window", "stop_threshold")  # what --resume
# takes from the command line, not the record: the budget and the stopping rule (they change no experience before)


def given(values: dict, names) -> dict:
    """The values among `names` that differ from RunConfig's defaults: what a resume was told to change (a
    default, e.g. budget 0, keeps the recorded value)."""
    defaults = {f.name: f.default for f in dataclasses.fields(RunConfig)}
    return {k: values[k] for k in names if k in values and values[k] != defaults[k]}


def grid_count(text: str) -> int:
    """A --grid count; `none` is 0 (--grid none: no test grid)."""
    return 0 if text.lower() == "none" else int(text)


def run_grid(source, config: RunConfig, progress: bool, shape=None):
    """The run's test grid (musel_ros.task.test_grid), or None for --grid none or a task that names no grid of
    its own when none is given: such a run measures by its held-out set or the prequential error
    (musel_ros.run.measures). shape: the grid's shape where the caller knows it (a served task's)."""
    if not config.has_grid:
        return None
    shape = shape or config.grid or None
    if shape is None and not source.has_own_grid():
        return None
    return test_grid.load(source, shape, config.grid_workers, progress=progress)


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="musel-run", description=__doc__.splitlines()[0],
                           formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    docs = describe(RunConfig)
    for field in dataclasses.fields(RunConfig):
        flag = "--" + field.name.replace("_", "-")
        if field.name == "settings":
            parser.add_argument(flag, nargs="+", metavar="NAME=VALUE", help=docs[field.name])
        elif isinstance(field.default, tuple):  # grid: a count per input dimension of the task, or none
            parser.add_argument(flag, type=grid_count, nargs="+", metavar="N", help=docs[field.name])
        else:
            parser.add_argument(flag, type=type(field.default), default=field.default, help=docs[field.name])
    parser.add_argument("--in-process", action="store_true",
                        help="run the musel_ros core in this process instead of calling the node graph")
    parser.add_argument("--resume", type=Path, metavar="RUN_DIR",
                        help="continue a stopped run with its recorded settings (other run options are ignored)")
    parser.add_argument("--runs-dir", type=Path, default=Path("runs"), help="where run folders are created")
    parser.add_argument("--run-id", help="name of the run folder (default: time-task-strategy-seed)")
    parser.add_argument("--wait-timeout", type=float, default=WAIT_TIMEOUT_S,
                        help="seconds to wait for the graph's services")
    parser.add_argument("--call-timeout", type=float, default=CALL_TIMEOUT_S,
                        help="seconds per service call; an Execute of n rows waits n x the task's execution_time_s "
                             "more (its description)")
    parser.add_argument("--sims", type=int, default=1,
                        help="sim nodes that push (/musel/sim, /musel/sim_1, ...: scripts/start_nodes.sh --sims N); "
                             "an iteration's k pushes are spread over them and run at once")
    parser.add_argument("--max-reconnects", type=int, default=RunOptions.max_reconnects,
                        help="times a run waits for a node that went away, rebuilds the state and goes on")
    parser.add_argument("--reconnect-timeout", type=float, default=RunOptions.reconnect_timeout,
                        help="seconds to wait for the graph to come back after a node went away")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--torch-threads", type=int, default=1,
                        help="torch CPU threads of the in-process model (the learner node's default is also 1)")
    parser.add_argument("--group", type=Path, metavar="SPEC",
                        help="run every run listed in SPEC (YAML, runs: [{run_id: ID, run: {OPTION: VALUE}}]) in "
                             "this process as one lockstep group, their models trained as one batched computation "
                             "(in-process; other run options are ignored; docs/STUDIES.md)")
    parser.add_argument("--world-processes", action=argparse.BooleanOptionalAction, default=True,
                        help="--group: each push world in a process of its own, so that pushes overlap the "
                             "group's other work on a second core (the same effects, bitwise)")
    parser.add_argument("--timing", type=Path, metavar="CSV",
                        help="--group: a row every 100 rounds of its wall and CPU seconds (what `musel-study "
                             "calibrate` prices a study's groups from)")
    return parser


def parse(argv=None) -> tuple[argparse.Namespace, RunConfig]:
    """Options and the run configuration (the recorded one for --resume); usage errors exit 2 with one line."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.sims < 1:
        parser.error(f"--sims must be at least 1, got {args.sims}")
    fields = {f.name for f in dataclasses.fields(RunConfig)}
    values = {k: v for k, v in vars(args).items() if k in fields and v is not None}
    try:
        if args.resume is not None:
            raised = given(values, RESUME_OVERRIDES)  # a budget raised, the stopping rule changed
            values, mode = recorded_run(args.resume)
            values.update(raised)
            args.in_process = mode == "in-process"
        config = RunConfig.from_values(values)
    except ValueError as exc:
        parser.error(str(exc))
    if config.task == SERVED and (args.in_process or args.group is not None):
        parser.error(f"--task {SERVED} is the task the graph's task node serves: it runs on the graph only")
    return args, config


def recorded_run(run_dir: Path) -> tuple[dict, str]:
    """(the run's recorded settings, its mode) from a run folder's config.yaml, for a resume; ValueError when it
    holds none."""
    try:
        recorded = RunFolder(run_dir).config()
        return dict(recorded["run"]), str(recorded["mode"])
    except (OSError, yaml.YAMLError, ValueError, KeyError, TypeError) as exc:
        raise ValueError(f"cannot resume {run_dir}: no readable config.yaml of a run ({exc})") from None


def group_spec(args) -> list[tuple[str, RunConfig]]:
    """(run id, RunConfig) of every run of a --group SPEC file; a bad file exits 2 with one line."""
    try:
        runs = yaml.safe_load(args.group.read_text())["runs"]
        spec = [(str(run["run_id"]), RunConfig.from_values(run["run"])) for run in runs]
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as exc:
        build_parser().error(f"--group {args.group}: not a group spec ({type(exc).__name__}: {exc})")
    if not spec:
        build_parser().error(f"--group {args.group}: no runs listed")
    if any(config.task == SERVED for _, config in spec):
        build_parser().error(f"--group {args.group}: a group runs in-process; --task {SERVED} runs on the graph only")
    if len({config.lockstep_key() for _, config in spec}) > 1:
        build_parser().error(f"--group {args.group}: the runs must share task, arm_mode, n_iter, m_init, k, "
                             "eval_every, grid and the model settings")
    return spec


def run_record(config: RunConfig, task_ref, grid, mode: str, command: list | None = None) -> dict:
    """The configuration record of a run (config.yaml) before the backend adds its own part; command: what started
    it (default: this process's command line)."""
    return {"run": to_dict(config), "mode": mode, **task_ref.record(),
            "test_grid": str(grid.path) if grid is not None else "", "test_points": len(grid.inputs) if grid is not None else 0,
            "numerics": numerics.record(), "code": provenance.this_process(),
            "command": command or sys.argv, "started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}


def main(argv=None) -> int:
    args, config = parse(argv)
    spec = group_spec(args) if args.group is not None else None
    from musel_ros.ros.convert import RecordCodec

    if spec is not None:
        return run_lockstep_group(args, spec, RecordCodec())
    options = RunOptions(runs_dir=args.runs_dir, run_id=args.run_id, resume=args.resume,
                         max_reconnects=args.max_reconnects, reconnect_timeout=args.reconnect_timeout,
                         progress=not args.no_progress)
    if not args.in_process:
        return run_on_graph(args, config, RecordCodec(), options)
    from musel_ros.run.task_kinds import grid_source

    task = config.task_ref()
    try:
        grid = run_grid(grid_source(task), config, progress=not args.no_progress)
    except ValueError as exc:  # a grid the task cannot have
        say(f"error: {exc}")
        return EXIT_FAILED
    return run_in_process(args, config, grid, run_record(config, task, grid, "in-process"), RecordCodec(), options)


def run_in_process(args, config, grid, record, codec, options) -> int:
    import torch

    from musel_ros.run.in_process import InProcessBackend
    from musel_ros.run.task_kinds import open_task

    # One thread, as learner_node uses: the thread count changes the last bits of training, and more threads
    # than free cores slow a round down by 100x (measured with two runs on two cores).
    torch.set_num_threads(args.torch_threads)
    record["torch_threads"] = args.torch_threads
    backend = InProcessBackend(open_task(config.task_ref()), config.model_config(), config.selector_config())
    try:
        return execute(backend, config, grid, record, codec, options)
    finally:
        backend.close()


def run_lockstep_group(args, spec, codec) -> int:
    import torch

    from musel_ros.run.lockstep import run_group

    configs = [config for _, config in spec]
    torch.set_num_threads(args.torch_threads)
    from musel_ros.run.task_kinds import grid_source

    try:
        grid = run_grid(grid_source(configs[0].task_ref()), configs[0], progress=not args.no_progress)
    except ValueError as exc:
        say(f"error: {exc}")
        return EXIT_FAILED
    records = [{**run_record(config, config.task_ref(), grid, "in-process"), "torch_threads": args.torch_threads}
               for config in configs]
    options = [RunOptions(runs_dir=args.runs_dir, run_id=run_id, progress=False) for run_id, _ in spec]
    statuses = run_group(configs, grid, records, codec, options, out=say, world_processes=args.world_processes,
                         timing=args.timing)
    if EXIT_INTERRUPTED in statuses:
        return EXIT_INTERRUPTED
    return EXIT_FAILED if any(statuses) else 0


def run_on_graph(args, config, codec, options) -> int:
    import rclpy
    from rclpy.signals import SignalHandlerOptions

    # Keep Python's SIGINT -> KeyboardInterrupt, so Ctrl-C finishes the log instead of killing the context.
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = rclpy.create_node(ORCHESTRATOR_NODE, namespace=NAMESPACE)
        executor = rclpy.executors.SingleThreadedExecutor()
        executor.add_node(node)
        return run_graph(node, executor, config, codec, options, call_timeout=args.call_timeout,
                         wait_timeout=args.wait_timeout, sims=args.sims)
    finally:
        rclpy.try_shutdown()


def run_graph(node, executor, config, codec, options, *, call_timeout: float, wait_timeout: float, sims: int,
              wrap=None) -> int:
    """One run on the graph through `node` (its clients; `executor` spins it): the backend, the test grid, then
    musel_ros.run.execute. wrap: backend -> the backend the run uses (the experiment action's, which stops on a
    cancel). Returns the exit status; errors are one line to options.report."""
    from musel_ros.ros.graph_backend import GraphBackend
    from musel_ros.run.task_kinds import grid_source
    from musel_ros.run.backend import ServiceError

    report = options.report or say
    try:
        backend = GraphBackend(node, executor, call_timeout, wait_timeout, sims)
        task = config.task_ref()
        if config.task == SERVED:  # known from the graph: its test grid is executed there
            task.bind(backend.name, backend.task_space, backend.world_hash)
            shape = tuple(config.grid or backend.description.test_grid) if config.has_grid else ()
            if shape and len(shape) != backend.task_space.input_dim:
                report(f"error: --grid has {len(shape)} counts, the served task {backend.name} has "
                       f"{backend.task_space.input_dim} inputs {backend.task_space.columns}")
                return EXIT_FAILED
            grid = run_grid(test_grid.TaskGrid(backend), config, options.progress, shape) if shape else None
        else:
            grid = run_grid(grid_source(task), config, progress=options.progress)
    except (ServiceError, ValueError) as exc:  # a graph that is not there, or serves a task that cannot be
        report(f"error: {exc}")  # (an invalid description, a grid it cannot have)
        return EXIT_FAILED
    record = run_record(config, task, grid, "graph", options.command)
    return execute(backend if wrap is None else wrap(backend), config, grid, record, codec, options)


def entry_point():
    numerics.pin_process()
    # SIGTERM (a supervisor, `kill`, a robot's e-stop script) ends a run as Ctrl-C does: the log so far complete
    # and resumable, exit status EXIT_INTERRUPTED.
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    sys.exit(main())


if __name__ == "__main__":
    entry_point()
