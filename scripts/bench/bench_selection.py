#!/usr/bin/env python3
"""Benchmark one selection of every strategy side by side at the paper's end of run: n training samples (3000),
C candidates (500, the paper's m_cand), k = 1 and k = 10, on one core; prints a table and writes JSON.

What is timed is Selector.finish (the ranking, MD and LP at the candidates), given the learner's answers: sigma
and the predicted effects for every strategy, and for LCMD and BAIT the deep-kernel features of the candidates and
of the training set. Those features cost the learner a forward pass of its MLP over C + n rows, timed apart
("features_ms"), since on the graph the learner does it in its Features service. The model is trained for a few
rounds on a smooth synthetic effect so that its predictions and features are not those of random weights.
The 1-minute load average is recorded, because other processes on the machine slow the timings; compare the
strategies' ratios to musel's within one run.

Usage: .venv/bin/python scripts/bench/bench_selection.py [--repeats 30] [--out results/bench_selection.json]
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
import torch

from musel_ros.model.config import ModelConfig
from musel_ros.model.effect_model import EffectModel
from musel_ros.selection.selector import Selector, needs_features
from musel_ros.selection.strategies import STRATEGIES
from musel_ros.world.synthetic import TASK, smooth_effect

SEED = 0
N_TRAIN, N_CANDIDATES = 3000, 500
BATCHES = (1, 10)
TRAINING_ROUNDS = 5
TARGET_MS = 20.0  # issue 21: a peer's selection should cost about what musel's does


def median_and_p90_ms(seconds: list[float]) -> dict:
    ms = np.asarray(seconds) * 1e3
    return {"median_ms": float(np.median(ms)), "p90_ms": float(np.percentile(ms, 90)), "n": len(ms)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--out", type=Path, default=Path("results/bench_selection.json"))
    args = parser.parse_args()
    torch.set_num_threads(1)
    load_before = os.getloadavg()[0]

    model = EffectModel(TASK, ModelConfig(seed=SEED))
    train = TASK.sample(N_TRAIN, np.random.default_rng(SEED))
    model.add(train, smooth_effect(train))
    for _ in range(TRAINING_ROUNDS):
        model.train_round()
    errors, effects = model.training_errors(), model.effects
    selector = Selector(TASK)
    selector.observe(1, train, errors)

    candidates = TASK.sample(N_CANDIDATES, np.random.default_rng(SEED + 1))
    prediction = model.predict(candidates)
    started = time.perf_counter()
    features = (model.features(candidates), model.features(train))
    feature_seconds = [time.perf_counter() - started]
    for _ in range(args.repeats - 1):
        started = time.perf_counter()
        model.features(np.concatenate([candidates, train]))
        feature_seconds.append(time.perf_counter() - started)

    results = {}
    for k in BATCHES:
        for strategy in STRATEGIES:
            seconds = []
            for repeat in range(args.repeats):
                pending = selector.begin(strategy, N_CANDIDATES, k, repeat, 1, train, errors, effects)
                pending = dataclasses.replace(pending, candidates=candidates)  # the ones predicted above
                started = time.perf_counter()
                selector.finish(pending, prediction.sigma, prediction.mean,
                                features if needs_features(strategy) else None)
                seconds.append(time.perf_counter() - started)
            results.setdefault(f"k={k}", {})[strategy] = median_and_p90_ms(seconds)
        reference = results[f"k={k}"]["musel"]["median_ms"]
        for strategy, timing in results[f"k={k}"].items():
            timing["ratio_to_musel"] = timing["median_ms"] / reference

    report = {
        "what": "Selector.finish at n training samples and C candidates, one thread; features_ms: the learner's "
                "MLP over C + n rows (LCMD and BAIT need it, a Features call on the graph)",
        "n_train": N_TRAIN, "n_candidates": N_CANDIDATES, "repeats": args.repeats, "target_median_ms": TARGET_MS,
        "selection": results, "features_ms": median_and_p90_ms(feature_seconds),
        "machine": {"platform": platform.platform(), "processor": platform.processor(), "cpus": os.cpu_count(),
                    "load_1min_start": load_before, "load_1min_end": os.getloadavg()[0]},
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    print(f"selection at n={N_TRAIN}, C={N_CANDIDATES}, one thread (median / p90 ms, ratio to musel):")
    for batch, timings in results.items():
        for strategy, t in timings.items():
            mark = "" if t["median_ms"] <= TARGET_MS else f"  over the {TARGET_MS:g} ms target"
            print(f"  {batch:5} {strategy:15} {t['median_ms']:7.2f} {t['p90_ms']:7.2f}  x{t['ratio_to_musel']:.2f}{mark}")
    f = report["features_ms"]
    print(f"  features of C + n rows (the learner's share for lcmd and bait): {f['median_ms']:.2f} / {f['p90_ms']:.2f}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
