#!/usr/bin/env python3
"""Benchmark one selection of every strategy side by side at the paper's end of run: n training samples (3000),
C candidates (500, the paper's m_cand), k = 1 and k = 10, on one core; prints a table and writes JSON.

--family picks the learner whose answers the strategies rank: svdkl (the paper's) or exact_gp (what auto serves on
a task of your own while n <= auto_exact_max), whose features for the kernel-batch peers are its random Fourier
features (ModelConfig.fourier_features per effect) instead of the SVDKL's 32; --n the training-set size (default:
3000, the paper's end of run, on svdkl; auto_exact_max, the most auto serves an exact GP at, on exact_gp);
--effects the synthetic task's number of effects (default 2, the push tasks'; 3 is the box's and the examples'),
which sets the width of the exact GP's features and the number of GPs whose covariance IVR and EPIG read.

What is timed is Selector.finish (the ranking, MD and LP at the candidates), given the learner's answers: sigma
and the predicted effects for every strategy, for the kernel-batch peers the deep-kernel features of the
candidates and of the training set, and for IVR and EPIG the joint covariance over the candidates and the R
reference inputs (SelectorConfig.reference_inputs). The learner's shares are timed apart ("features_ms": a forward
pass of its MLP over C + n rows, its Features service on the graph; "joint_covariance_ms": its JointCovariance
service over C + R rows), since on the graph the learner computes them. The model is trained for a few
rounds on a smooth synthetic effect so that its predictions and features are not those of random weights.
The 1-minute load average is recorded, because other processes on the machine slow the timings; compare the
strategies' ratios to musel's within one run.

With --cost-model the family's peer prices in the study estimate's cost model (musel_ros/study/cost_model.json,
`peer_select`, musel_ros.study.estimate) are set from this run, for its family and number of effects: each peer's
median at k = 1 plus the learner's share, minus musel's, at this n, as `linear_s` (falling to zero with n below the least n measured) or, for IVR and EPIG,
`fixed_s` (held: on the SVDKL the covariance is over C + R rows whatever n).

Usage: .venv/bin/python scripts/bench/bench_selection.py [--family svdkl|exact_gp] [--n N] [--effects E]
       [--repeats 30] [--out results/bench_selection.json (svdkl at 3000, 2 effects),
       results/bench_selection_<family>_<n>[_<E>effects].json] [--cost-model]
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import time
from pathlib import Path
from typing import Callable

import numpy as np
import torch

from musel_ros.model import families
from musel_ros.model.config import EXACT_GP, SVDKL, ModelConfig
from musel_ros.task import EffectDimension, TaskSpace
from musel_ros.selection.selector import Selector, needs_covariance, needs_features
from musel_ros.selection.strategies import PEER_STRATEGIES, STRATEGIES
from musel_ros.study import estimate
from musel_ros.world.synthetic import TASK, smooth_effect

SEED = 0
EFFECTS = len(TASK.effects)  # the push tasks' two
N_TRAIN = {SVDKL: 3000, EXACT_GP: ModelConfig().auto_exact_max}
N_CANDIDATES = 500
BATCHES = (1, 10)
TRAINING_ROUNDS = 5
TARGET_MS = 20.0  # issue 21: a peer's selection should cost about what musel's does


def median_and_p90_ms(seconds: list[float]) -> dict:
    ms = np.asarray(seconds) * 1e3
    return {"median_ms": float(np.median(ms)), "p90_ms": float(np.percentile(ms, 90)), "n": len(ms)}


def widened(effects: int) -> tuple[TaskSpace, Callable[[np.ndarray], np.ndarray]]:
    """The synthetic task with `effects` effects (at least one) and the training effects' function: smooth_effect's
    dx and dy, then mixtures of them (effect j: dx cos j + dy sin j), each as smooth as they are."""
    if effects < 1:
        raise SystemExit(f"bench_selection.py: --effects must be at least 1, got {effects}")
    names = [e.name for e in TASK.effects] + [f"mix{j}" for j in range(len(TASK.effects), effects)]
    space = TaskSpace(TASK.inputs, tuple(EffectDimension(name, "m", TASK.effects[0].scale)
                                         for name in names[:effects]), TASK.region)

    def effect(raw):
        dx, dy = smooth_effect(raw).T
        return np.column_stack([dx, dy] + [dx * np.cos(j) + dy * np.sin(j) for j in range(2, effects)])[:, :effects]
    return space, effect


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--family", choices=tuple(N_TRAIN), default=SVDKL,
                        help="the learner whose answers the strategies rank")
    parser.add_argument("--n", type=int, help="training samples (default: 3000 on svdkl, auto_exact_max on "
                                              "exact_gp)")
    parser.add_argument("--effects", type=int, default=EFFECTS, help="the synthetic task's number of effects")
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--out", type=Path, help="default: results/bench_selection.json for svdkl at 3000, "
                                                 "results/bench_selection_<family>_<n>.json for another")
    parser.add_argument("--cost-model", action="store_true",
                        help="set the family's peer selection costs in musel_ros/study/cost_model.json")
    args = parser.parse_args()
    n_train = args.n or N_TRAIN[args.family]
    width = "" if args.effects == EFFECTS else f"_{args.effects}effects"
    out = args.out or Path("results", "bench_selection.json" if (args.family, n_train, width) == (
        SVDKL, N_TRAIN[SVDKL], "") else f"bench_selection_{args.family}_{n_train}{width}.json")
    task, effect = widened(args.effects)
    torch.set_num_threads(1)
    load_before = os.getloadavg()[0]

    model = families.build(task, ModelConfig(seed=SEED, model=args.family))
    train = task.sample(n_train, np.random.default_rng(SEED))
    model.add(train, effect(train))
    for _ in range(TRAINING_ROUNDS):
        model.train_round()
    errors, effects = model.training_errors(), model.effects
    selector = Selector(task)
    selector.observe(1, train, errors)

    candidates = task.sample(N_CANDIDATES, np.random.default_rng(SEED + 1))
    prediction = model.predict(candidates)
    started = time.perf_counter()
    features = (model.features(candidates), model.features(train))
    feature_seconds = [time.perf_counter() - started]
    for _ in range(args.repeats - 1):
        started = time.perf_counter()
        model.features(np.concatenate([candidates, train]))
        feature_seconds.append(time.perf_counter() - started)

    reference = selector.begin("ivr", N_CANDIDATES, 1, 0, 1, train, errors, effects).reference
    joint_rows = np.concatenate([candidates, reference])
    covariance_seconds = []
    for _ in range(args.repeats):
        started = time.perf_counter()
        joint = model.joint_covariance(joint_rows)
        covariance_seconds.append(time.perf_counter() - started)
    covariance = (joint.latent, joint.noise)

    results = {}
    for k in BATCHES:
        for strategy in STRATEGIES:
            seconds = []
            for repeat in range(args.repeats):
                pending = selector.begin(strategy, N_CANDIDATES, k, repeat, 1, train, errors, effects)
                # the candidates (and reference inputs) the learner answered for above
                pending = dataclasses.replace(pending, candidates=candidates, reference=reference[:len(
                    pending.reference)])
                started = time.perf_counter()
                selector.finish(pending, prediction.sigma, prediction.mean,
                                features if needs_features(strategy) else None,
                                covariance if needs_covariance(strategy) else None)
                seconds.append(time.perf_counter() - started)
            results.setdefault(f"k={k}", {})[strategy] = median_and_p90_ms(seconds)
        musel_ms = results[f"k={k}"]["musel"]["median_ms"]
        for strategy, timing in results[f"k={k}"].items():
            timing["ratio_to_musel"] = timing["median_ms"] / musel_ms

    report = {
        "date": time.strftime("%Y-%m-%d"),
        "what": "Selector.finish at n training samples and C candidates, one thread; features_ms: the learner's "
                "MLP over C + n rows (the kernel-batch peers need it, a Features call on the graph); "
                "joint_covariance_ms: the learner's joint covariance over C + R rows (ivr and epig, a "
                "JointCovariance call on the graph)",
        "family": args.family, "effects": args.effects, "n_train": n_train, "n_candidates": N_CANDIDATES,
        "feature_dim": int(features[0].shape[1]), "reference_inputs": len(reference),
        "repeats": args.repeats, "target_median_ms": TARGET_MS,
        "selection": results, "features_ms": median_and_p90_ms(feature_seconds),
        "joint_covariance_ms": median_and_p90_ms(covariance_seconds),
        "machine": {"platform": platform.platform(), "processor": platform.processor(), "cpus": os.cpu_count(),
                    "load_1min_start": load_before, "load_1min_end": os.getloadavg()[0]},
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(report, indent=2) + "\n")
    print(f"selection on {args.family}'s answers at n={n_train}, {args.effects} effects, C={N_CANDIDATES}, one thread (median / p90 ms, "
          "ratio to musel):")
    for batch, timings in results.items():
        for strategy, t in timings.items():
            mark = "" if t["median_ms"] <= TARGET_MS else f"  over the {TARGET_MS:g} ms target"
            print(f"  {batch:5} {strategy:15} {t['median_ms']:7.2f} {t['p90_ms']:7.2f}  x{t['ratio_to_musel']:.2f}{mark}")
    f = report["features_ms"]
    print(f"  features of C + n rows (the learner's share for the kernel-batch peers): {f['median_ms']:.2f} / "
          f"{f['p90_ms']:.2f}")
    c = report["joint_covariance_ms"]
    print(f"  joint covariance of C + R rows (the learner's share for ivr and epig): {c['median_ms']:.2f} / "
          f"{c['p90_ms']:.2f}")
    print(f"wrote {out}")
    if args.cost_model:
        write_peer_costs(report, out)


def write_peer_costs(report: dict, source: Path) -> None:
    """The peer selection costs of the family at the benchmark's number of effects (seconds per selection beyond
    musel's, the learner's share included) into the study estimate's cost model."""
    timings, musel = report["selection"]["k=1"], report["selection"]["k=1"]["musel"]["median_ms"]
    linear, fixed = {}, {}
    for strategy in PEER_STRATEGIES:
        if needs_covariance(strategy):
            fixed[strategy] = (timings[strategy]["median_ms"] + report["joint_covariance_ms"]["median_ms"] - musel) / 1e3
        else:
            share = report["features_ms"]["median_ms"] if needs_features(strategy) else 0.0
            linear[strategy] = (timings[strategy]["median_ms"] + share - musel) / 1e3
    model = json.loads(estimate.COST_MODEL_FILE.read_text())
    by_effects = model.setdefault(estimate.PEER_SELECT_KEY, {}).setdefault(report["family"], {})
    family, n = by_effects.setdefault(str(report["effects"]), {}), str(report["n_train"])
    for kind, prices in (("linear_s", linear), ("fixed_s", fixed)):
        for strategy, seconds in prices.items():
            points = {**family.setdefault(kind, {}).get(strategy, {}), n: round(seconds, 5)}
            family[kind][strategy] = dict(sorted(points.items(), key=lambda point: int(point[0])))
    family.setdefault("by", {})[n] = (
        f"scripts/bench/bench_selection.py --cost-model --family {report['family']} --effects {report['effects']} "
        f"--n {n} ({source}, "
        f"{report['date']}): median finish() at C={report['n_candidates']}, k=1, plus the learner's features or "
        "joint covariance, minus musel's")
    estimate.COST_MODEL_FILE.write_text(json.dumps(model, indent=1) + "\n")
    print(f"wrote the peers' selection costs into {estimate.COST_MODEL_FILE}")


if __name__ == "__main__":
    main()
