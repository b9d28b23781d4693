#!/usr/bin/env python3
"""Does the study estimate hold? Each study of STUDIES is estimated as `musel-study run --dry-run` estimates it,
then run with `musel-study run` (a fresh study folder, the paper grids cached beforehand), and its measured wall
time is set beside the estimate (issue 39, item 2).

    .venv/bin/python scripts/bench/check_estimate.py [--only NAME ...] [--out results/estimate_check.json] [--plot]
    .venv/bin/python scripts/bench/check_estimate.py --only paper --from-study STUDY_DIR

Run it alone on the machine, after `musel-study calibrate` (the estimate prices what the cost model measured on
this machine; another load makes every study slower). Each study takes a few minutes to a quarter of an hour here,
but `paper`, the paper preset itself, about 2.3 h: run that one as users do (`musel-study run --preset paper`, in a
fresh clone) and give its folder with --from-study, which takes the measured wall time from its study.yaml. The
JSON gets each study's entry as it finishes (earlier entries of other studies kept).
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
MUSEL_STUDY = str(Path(sys.executable).with_name("musel-study"))
# name -> (what it stands for, musel-study run arguments)
STUDIES = {
    "paper-3000": ("the paper preset's settings at full length (3000 iterations), fewer runs: groups of 3 on both "
                   "spheres", ["--preset", "paper", "--strategies", "musel", "random", "--seeds", "3"]),
    "field-one-sphere-1000": ("a field leg: the peers (gsy, igs, lcmd, bait) beside random, md, musel",
                              ["--preset", "field-one-sphere", "--strategies", "random", "md", "musel", "gsy",
                               "igs", "lcmd", "bait", "--seeds", "2", "--n-iter", "1000"]),
    "throw-300": ("a study of a task of your own (examples/throw.py, the auto model family): "
                  "results/study_throw's command", ["--preset", "quick", "--tasks", "examples/throw.py:TASK",
                                                    "--strategies", "random", "md", "musel", "gsy", "igs",
                                                    "--seeds", "5", "--n-iter", "300", "--eval-every", "50",
                                                    "--workers", "1"]),
    "throw-peers-300": ("the peers that rank on the learner's features or joint covariance (maxdet, kmeanspp, ivr, "
                        "epig) on a task of your own, where auto serves an exact GP: the field-examples leg's "
                        "settings", ["--preset", "quick", "--tasks", "examples/throw.py:TASK", "--strategies",
                                     "maxdet", "kmeanspp", "ivr", "epig", "--seeds", "2", "--n-iter", "300",
                                     "--eval-every", "50"]),
    "examples-peers-300": ("the field-examples leg's second part as it ran (maxdet, kmeanspp, ivr, epig on both "
                           "example tasks, 5 seeds: 40 runs on auto's exact GPs, three effects)",
                           ["--preset", "quick", "--tasks", "examples/throw.py:TASK", "examples/planar_arm.py:TASK",
                            "--strategies", "maxdet", "kmeanspp", "ivr", "epig", "--seeds", "5", "--n-iter", "300",
                            "--eval-every", "50"]),
    "paper": ("the paper preset itself: 110 runs of 3000 iterations in 12 groups", ["--preset", "paper"]),
    "two-sphere-peers-1000": ("the same peers on the SVDKL (features and covariance from the deep kernel) on a push "
                              "task, as field-two-sphere runs them", ["--preset", "field-two-sphere", "--strategies",
                                                                      "maxdet", "kmeanspp", "ivr", "epig", "--seeds",
                                                                      "2", "--n-iter", "1000"]),
}


def dry_run(arguments: list[str], study_dir: Path):
    """`musel-study run ARGUMENTS --dry-run` on study_dir: its StudyResult (the plan, and the estimate it prints)."""
    from musel_ros.study.cli import build_parser
    from musel_ros.study.presets import customize, get_preset
    from musel_ros.study.runner import run_study

    args = build_parser().parse_args(["run", *arguments])
    preset = customize(get_preset(args.preset), tasks=args.tasks, strategies=args.strategies, seeds=args.seeds,
                       n_iter=args.n_iter, eval_every=args.eval_every, grid=args.grid)
    return run_study(study_dir, preset, workers=args.workers, out=lambda line: None, dry_run=True,
                     group_size=args.group_size)


def run_here(arguments: list[str], name: str) -> tuple[subprocess.CompletedProcess, float]:
    """`musel-study run ARGUMENTS` in a fresh study folder: (its result, its wall time)."""
    with tempfile.TemporaryDirectory(prefix=f"check-estimate-{name}-") as tmp:
        command = [MUSEL_STUDY, "run", *arguments, "--study-dir", str(Path(tmp) / "study"), "--no-progress"]
        started = time.monotonic()
        result = subprocess.run(command, cwd=REPO, capture_output=True, text=True)
        return result, time.monotonic() - started


def measured_apart(study_dir: Path, arguments: list[str], planned: list[str]) -> tuple[float, dict]:
    """(the wall time, the code) of the study that `musel-study run ARGUMENTS` ran whole in study_dir: its
    study.yaml's one part (nothing completed before it, nothing failed, not interrupted), its runs `planned` (the
    arguments' plan), its code that of its runs' config.yaml. ValueError, one line, for a folder that is not that."""
    import yaml

    from musel_ros.run.folder import RunFolder

    record = yaml.safe_load((study_dir / "study.yaml").read_text())
    parts = record.get("parts", [])
    if record.get("runs") != planned:
        raise ValueError(f"{study_dir} planned other runs than musel-study run {shlex.join(arguments)}")
    if len(parts) != 1 or parts[0].get("ran") != len(planned) or parts[0]["failed"] or parts[0]["interrupted"]:
        raise ValueError(f"{study_dir} did not run its {len(planned)} runs whole in one invocation: {parts}")
    codes = {repr(RunFolder(study_dir / "runs" / name).config()["code"]) for name in planned}
    if len(codes) != 1:
        raise ValueError(f"{study_dir}'s runs were made by {len(codes)} versions of the code")
    return parts[0]["elapsed_s"], RunFolder(study_dir / "runs" / planned[0]).config()["code"]


def plot(report: dict, path: Path) -> None:
    """Estimated against measured wall time per study (bars), drawn on a bare Figure (no pyplot)."""
    from matplotlib.figure import Figure

    names = list(report["studies"])
    estimated = [report["studies"][n]["estimated_s"] / 60 for n in names]
    measured = [report["studies"][n]["measured_s"] / 60 for n in names]
    fig = Figure(figsize=(9.0, 3.8))
    ax = fig.subplots()
    x = np.arange(len(names))
    ax.bar(x - 0.2, estimated, 0.4, label="estimated (--dry-run)")
    ax.bar(x + 0.2, measured, 0.4, label="measured")
    for i, (e, m) in enumerate(zip(estimated, measured)):
        ax.text(i, max(e, m) * 1.02, f"x{e / m:.2f}", ha="center", fontsize=8)
    ax.set_ylim(0, 1.15 * max(estimated + measured))
    ax.set_xticks(x, [f"{n}\n{report['studies'][n]['cost_model']['measured']}" for n in names], fontsize=7)
    ax.set_ylabel("wall time [min]")
    ax.set_title("the study estimate against the measured wall time (under each: its cost model's date)",
                 fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", nargs="+", choices=sorted(STUDIES), help="these studies only")
    parser.add_argument("--out", type=Path, default=REPO / "results" / "estimate_check.json",
                        help="the JSON; its figure beside it (.png)")
    parser.add_argument("--plot", action="store_true", help="only draw the figure of the JSON there is")
    parser.add_argument("--from-study", type=Path, metavar="STUDY_DIR",
                        help="with one --only NAME: NAME's measured wall time from a study folder where musel-study "
                             "ran it whole, alone on this machine, instead of running it here")
    args = parser.parse_args(argv)
    if args.from_study and len(args.only or ()) != 1:
        parser.error("--from-study takes exactly one --only NAME")
    if args.plot:
        plot(json.loads(args.out.read_text()), args.out.with_suffix(".png"))
        print(f"wrote {args.out.with_suffix('.png')}")
        return 0
    from musel_ros.provenance import code_record
    from musel_ros.study.estimate import cost_model, format_duration

    report = json.loads(args.out.read_text()) if args.out.exists() else {}
    report["what"] = ("the study estimate (musel-study run --dry-run) against the measured wall time of the same "
                      "study run alone on the machine it was calibrated on (scripts/bench/check_estimate.py); each "
                      "study names its machine and the cost model that priced it")
    studies = report.setdefault("studies", {})
    for name in args.only or list(STUDIES):
        what, arguments = STUDIES[name]
        with tempfile.TemporaryDirectory(prefix=f"check-estimate-{name}-") as tmp:
            plan = dry_run(arguments, Path(tmp) / "study")
        estimate = plan.estimated_s
        entry = {"what": what, "command": shlex.join(["musel-study", "run", *arguments]),
                 "machine": {"cpus": os.cpu_count(), "platform": platform.platform()},
                 "cost_model": {"measured": cost_model()["measured"], "code": cost_model()["code"]},
                 "estimated_s": round(estimate, 1)}
        if args.from_study:
            try:
                measured, code = measured_apart(args.from_study, arguments, plan.planned)
            except (OSError, ValueError, KeyError) as exc:
                parser.exit(2, f"check_estimate: {exc}\n")
            entry |= {"code": code, "measured_in": str(args.from_study)}
        else:
            print(f"{name}: estimated {format_duration(estimate)}; running musel-study run {shlex.join(arguments)}",
                  flush=True)
            load = os.getloadavg()[0]
            result, measured = run_here(arguments, name)
            if result.returncode != 0:
                print(result.stdout[-2000:] + result.stderr[-2000:], file=sys.stderr)
                return 1
            entry |= {"code": code_record(), "load_1min_start": load,
                      "last_lines": result.stdout.strip().splitlines()[-2:]}
        studies[name] = entry | {"measured_s": round(measured, 1),
                                 "estimate_over_measured": round(estimate / measured, 3)}
        print(f"{name}: estimated {format_duration(estimate)}, measured {format_duration(measured)} "
              f"(x{estimate / measured:.3f})", flush=True)
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(report, indent=1) + "\n")
    plot(report, args.out.with_suffix(".png"))
    print(f"wrote {args.out} and {args.out.with_suffix('.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
