"""musel-model: use the model a run learned (its folder's model.pt, musel_ros.run.trained_model) without ROS.

  musel-model describe RUN                             the task's inputs and effects, the model and its samples
  musel-model predict RUN --inputs FILE.csv [--out OUT.csv]
        FILE.csv has a header naming the task's input dimensions (other columns are carried along); OUT.csv (default:
        stdout) has those columns, then <effect>_mean and <effect>_std per effect (in the effect's unit) and sigma.

A usage error ends with one line on stderr and status 2; a folder that is not a run, a run without a model, a
damaged checkpoint or inputs that do not fit the task with one line and status 1.
"""
from __future__ import annotations

import csv
import sys
from pathlib import Path

import numpy as np

from musel_ros.command_line import OneLineParser

PROG = "musel-model"
EXIT_FAILED = 1


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog=PROG, description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    describe = commands.add_parser("describe", help="the run's task and model")
    describe.add_argument("run", type=Path, metavar="RUN", help="a run folder")
    predict = commands.add_parser("predict", help="mean and std per effect for inputs from a CSV file")
    predict.add_argument("run", type=Path, metavar="RUN", help="a run folder")
    predict.add_argument("--inputs", type=Path, required=True, metavar="FILE.csv",
                         help="a header naming the task's input dimensions, one row per input")
    predict.add_argument("--out", type=Path, metavar="OUT.csv", help="where the predictions go (default: stdout)")
    return parser


def read_inputs(path: Path, names: tuple[str, ...]) -> tuple[list[dict], np.ndarray]:
    """(the CSV's rows, their task inputs as an N x len(names) array); ValueError naming what does not fit."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise ValueError(f"{path}: cannot read it ({exc})") from None
    missing = [name for name in names if not rows or name not in rows[0]]
    if not rows:
        raise ValueError(f"{path}: no rows (a header naming {', '.join(names)}, then one row per input)")
    if missing:
        raise ValueError(f"{path}: no column {', '.join(missing)} (the task's inputs: {', '.join(names)})")
    try:
        raw = np.array([[float(row[name]) for name in names] for row in rows])
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{path}: an input is not a number ({exc})") from None
    return rows, raw


def predict(args) -> int:
    from musel_ros.run.trained_model import load_run

    model = load_run(args.run)
    space = model.task_space
    rows, raw = read_inputs(args.inputs, space.input_names)
    prediction = model.predict(raw)
    columns = [*rows[0], *(f"{e}_{what}" for e in space.effect_names for what in ("mean", "std")), "sigma"]
    out = open(args.out, "w", newline="") if args.out else sys.stdout
    try:
        writer = csv.DictWriter(out, fieldnames=columns)
        writer.writeheader()
        for row, mean, std, sigma in zip(rows, prediction.mean, prediction.std, prediction.sigma):
            values = {f"{e}_{what}": repr(float(v)) for e, m, s in zip(space.effect_names, mean, std)
                      for what, v in (("mean", m), ("std", s))}
            writer.writerow({**row, **values, "sigma": repr(float(sigma))})
    finally:
        if args.out:
            out.close()
    if args.out:
        print(f"{PROG}: {len(rows)} predictions -> {args.out}", file=sys.stderr)
    return 0


def describe(args) -> int:
    from musel_ros.run.trained_model import load_run

    model = load_run(args.run)
    space = model.task_space
    print(f"model:   {model.family} ({model.describe()}), {model.n_samples} samples")
    print("inputs:  " + ", ".join(f"{d.name} [{d.unit}] {d.lower:g}..{d.upper:g}" for d in space.inputs))
    print("effects: " + ", ".join(f"{d.name} [{d.unit}]" for d in space.effects))
    return 0


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return {"predict": predict, "describe": describe}[args.command](args)
    except ValueError as exc:  # load_run's and read_inputs' one line, and inputs the task refuses
        print(f"{PROG}: {exc}", file=sys.stderr)
        return EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
