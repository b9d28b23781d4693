"""musel-study: run, aggregate and plot a MUSEL study (tasks x strategies x seeds of in-process runs);
docs/STUDIES.md.

  musel-study run --preset quick|paper [--study-dir studies/<name>] [--workers 2] [--seeds N] [--n-iter N] ...
  musel-study aggregate --study-dir DIR       -> DIR/summary.csv, DIR/auc.csv, DIR/paired.csv, leaderboard
  musel-study figures --study-dir DIR         -> DIR/figures/*.png with a CSV of the numbers beside each
  musel-study export --study-dir DIR --to R   -> R/runs/<run>/: each completed run's record, to commit (no logs)
  musel-study all --preset quick [...]        run + aggregate + figures
  musel-study calibrate [--n-iter 3000]       measure the cost model of the time estimate (real groups, ~15 min)

`run` is resumable: completed runs are skipped, unfinished ones are removed and run again. Bad input ends with one
line on stderr and status 2; failed runs give status 1; Ctrl-C stops the running runs cleanly (status 130).
The logic lives in the other modules of musel_ros.study. Only `run` loads the runner (and, in its workers, torch
and pybullet).
"""
from __future__ import annotations

import sys
from pathlib import Path

from musel_ros import numerics
from musel_ros.command_line import EXIT_USAGE, OneLineParser
from musel_ros.selection.strategies import STRATEGIES
from musel_ros.study import StudyError
from musel_ros.study.aggregate import aggregate
from musel_ros.study.analysis import BOUNDARY_BAND_M
from musel_ros.study.figures import make_figures
from musel_ros.study.presets import DEFAULT_GROUP_SIZE, PRESETS, customize, get_preset
from musel_ros.study.records import export_records
from musel_ros.world.config import TASKS

PROG = "musel-study"
EXIT_FAILED, EXIT_INTERRUPTED = 1, 130


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog=PROG, description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    for name in ("run", "all"):
        sub = commands.add_parser(name, help="run a study" + (", then aggregate and plot it" if name == "all" else ""))
        sub.add_argument("--preset", required=True, help=f"one of {', '.join(PRESETS)}")
        sub.add_argument("--study-dir", type=Path, help="study folder (default: studies/<preset>)")
        sub.add_argument("--workers", type=int, default=2,
                         help="lockstep groups at a time (one process each); with --ray local, the local Ray CPUs")
        sub.add_argument("--group-size", type=int, default=DEFAULT_GROUP_SIZE,
                         help="runs per lockstep group (one process, models trained as one batched computation)")
        sub.add_argument("--ray", metavar="ADDRESS",
                         help="run each group as a Ray task on the cluster at ADDRESS (e.g. HEAD_IP:6379 or "
                              "auto), or 'local' for a Ray instance on this machine (docs/STUDIES.md)")
        sub.add_argument("--tasks", nargs="+", metavar="TASK",
                         help=f"only these tasks ({', '.join(TASKS)}, or one of your own as path/to/file.py:NAME)")
        sub.add_argument("--strategies", nargs="+", metavar="STRATEGY",
                         help=f"exactly these strategies on every task ({', '.join(STRATEGIES)})")
        sub.add_argument("--seeds", type=int, help="seeds 0..N-1 for every task and strategy")
        sub.add_argument("--n-iter", type=int, help="iterations per run")
        sub.add_argument("--eval-every", type=int, help="test-RMSE evaluation every this many iterations")
        sub.add_argument("--grid", type=int, nargs=3, metavar=("ALPHA", "X", "Y"),
                         help="test grid points per axis for every task (default: the paper's grids)")
        sub.add_argument("--lp-log-every", type=int, help="LP snapshot every this many training rounds")
        sub.add_argument("--dry-run", action="store_true", help="print the plan and the time estimate, run nothing")
        sub.add_argument("--no-progress", action="store_true", help="no progress bar while a test grid is simulated")
    for name, what in (("aggregate", "write summary.csv and auc.csv"), ("figures", "write figures/*.png + .csv")):
        sub = commands.add_parser(name, help=what)
        sub.add_argument("--study-dir", type=Path, required=True, help="study folder")
    sub = commands.add_parser("export", help="copy the records of the completed runs (config, summary, metrics; "
                                             "no logs) into a folder to commit")
    sub.add_argument("--study-dir", type=Path, required=True, help="study folder")
    sub.add_argument("--to", type=Path, required=True,
                     help="records folder (laid out as a study: copy its runs/ back into a study folder to go on)")
    sub = commands.add_parser("calibrate", help="measure the cost model of the time estimate on real lockstep "
                                                "groups (about 15 min) and write it")
    sub.add_argument("--n-iter", type=int, default=3000, help="iterations of the calibration groups")
    sub.add_argument("--workers", type=int, default=2, help="groups at a time, as a study's --workers")
    sub.add_argument("--out", type=Path, help="where to write it (default: the estimate's own cost_model.json)")
    for sub in (commands.choices["figures"], commands.choices["all"]):
        sub.add_argument("--band", type=float, default=BOUNDARY_BAND_M,
                         help="boundary band of the boundary counts: distance to the region's edge [m]")
    return parser


def say(line: str):
    print(line, flush=True)


def run(args) -> int:
    from musel_ros.study.runner import run_study

    preset = customize(get_preset(args.preset), tasks=args.tasks, strategies=args.strategies,
                       seeds=args.seeds, n_iter=args.n_iter, eval_every=args.eval_every, grid=args.grid,
                       lp_log_every=args.lp_log_every)
    study_dir = args.study_dir or Path("studies") / preset.name
    result = run_study(study_dir, preset, workers=args.workers, out=say, progress=not args.no_progress,
                       dry_run=args.dry_run, group_size=args.group_size, ray_address=args.ray)
    if result.interrupted:
        return EXIT_INTERRUPTED
    return EXIT_FAILED if result.failed else 0


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        if args.command == "run":
            return run(args)
        if args.command == "aggregate":
            aggregate(args.study_dir, out=say)
            return 0
        if args.command == "export":
            export_records(args.study_dir, args.to, out=say)
            return 0
        if args.command == "calibrate":
            from musel_ros.study.calibrate import calibrate
            from musel_ros.study.estimate import COST_MODEL_FILE

            calibrate(args.n_iter, args.workers, args.out or COST_MODEL_FILE, out=say)
            return 0
        if args.command == "figures":
            make_figures(args.study_dir, out=say, band=args.band)
            return 0
        status = run(args)  # all
        if status == EXIT_INTERRUPTED or args.dry_run:
            return status
        study_dir = args.study_dir or Path("studies") / args.preset
        aggregate(study_dir, out=say)
        make_figures(study_dir, out=say, band=args.band)
        return status
    except StudyError as exc:
        print(f"{PROG}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE


def entry_point():
    numerics.pin_process()  # the runs inherit the pinned environment
    sys.exit(main())


if __name__ == "__main__":
    entry_point()
