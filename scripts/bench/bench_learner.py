#!/usr/bin/env python3
"""Benchmark the SVDKL effect model: the fused ELBO against gpytorch's own; prints a table and writes JSON.

Measures, for both ELBO implementations (ModelConfig.elbo = "fused" | "gpytorch", same model, same batch size):
ms per training round (one epoch over min(n, m_train) samples) at several training-set sizes n (median and p90 over
repeats after warm-up), ms to predict 500 candidates, an estimate of the FLOPs of one fused epoch against a matmul
peak measured on this machine (how far the round is from compute-bound), and the test RMSE after a number of rounds
on a smooth synthetic effect of (alpha, x, y): on a fixed training set, and on one that grows every round.
Everything runs on one thread (torch.set_num_threads(1)); the 1-minute load average is recorded, because other
processes on the machine slow the timings.

Usage: .venv/bin/python scripts/bench/bench_learner.py [--quick] [--out results/bench_learner.json]
"""
from __future__ import annotations

import argparse
import json
import math
import os
import platform
import time
from pathlib import Path

import numpy as np
import torch

from musel_ros.model.config import ModelConfig
from musel_ros.model.effect_model import EffectModel
from musel_ros.world.synthetic import TASK, smooth_effect

SEED = 0
IMPLEMENTATIONS = ("fused", "gpytorch")
ROUND_SIZES = (100, 500, 1000, 2000, 3000)
PREDICT_CANDIDATES = 500          # the paper's m_cand
PEAK_MATMUL_SIZE = 2048
TEST_GRID = (25, 20, 20)          # the paper's one-sphere test grid (alpha x pos_x x pos_y)


def stats_ms(seconds) -> dict:
    ms = np.asarray(seconds) * 1e3
    return {"median_ms": float(np.median(ms)), "p90_ms": float(np.percentile(ms, 90)), "n": len(ms)}


def model_with_data(n: int, elbo: str, seed: int = SEED) -> EffectModel:
    model = EffectModel(TASK, ModelConfig(elbo=elbo, seed=seed))
    raw = TASK.sample(n, np.random.default_rng(seed + n))
    model.add(raw, smooth_effect(raw))
    return model


def bench_rounds(sizes, repeats: dict, warmup: int) -> dict:
    results = {}
    for elbo in IMPLEMENTATIONS:
        for n in sizes:
            model = model_with_data(n, elbo)
            for _ in range(warmup):
                model.train_round()
            results[f"{elbo}/n={n}"] = stats_ms([model.train_round().wall_time for _ in range(repeats[elbo])])
    return results


def bench_predict(repeats: int) -> dict:
    candidates = TASK.sample(PREDICT_CANDIDATES, np.random.default_rng(SEED))
    results = {}
    for elbo in IMPLEMENTATIONS:
        model = model_with_data(500, elbo)
        model.train_round()
        model.predict(candidates)  # warm-up
        times = []
        for _ in range(repeats):
            start = time.perf_counter()
            model.predict(candidates)
            times.append(time.perf_counter() - start)
        results[elbo] = stats_ms(times)
    return results


def measured_peak_flops() -> float:
    """FLOP/s of a large float32 matmul on one thread: the compute limit the round is compared against."""
    a, b = torch.randn(PEAK_MATMUL_SIZE, PEAK_MATMUL_SIZE), torch.randn(PEAK_MATMUL_SIZE, PEAK_MATMUL_SIZE)
    a @ b
    times = []
    for _ in range(3):
        start = time.perf_counter()
        a @ b
        times.append(time.perf_counter() - start)
    return 2 * PEAK_MATMUL_SIZE ** 3 / min(times)


def epoch_flops(n_samples: int, config: ModelConfig, n_outputs: int = 2) -> dict:
    """Multiply-add count (x2) of one fused epoch: the matmuls of the MLP (backward ~2x forward), the kernel and
    its gradient, Cholesky and triangular inverse (M^3 / 3 each), the whitened predictive and its gradient, Adam."""
    widths = (TASK.encoded_dim, *config.hidden_sizes)
    mlp_per_sample = 2 * sum(a * b for a, b in zip(widths[:-1], widths[1:]))
    m, d, t = config.n_inducing, config.hidden_sizes[-1], n_outputs
    n_parameters = sum(a * b + b for a, b in zip(widths[:-1], widths[1:])) + t * (m * d + m + m * m + 4)
    samples = min(n_samples, config.m_train)
    steps = math.ceil(samples / config.batch_size)
    batch = samples / steps
    per_step = {
        "mlp": 3 * mlp_per_sample * batch,
        "kernel": 3 * 2 * t * m * (m + batch) * d,                     # exponent [Z; z] and its two gradients
        "cholesky_and_inverse": t * 2 * m ** 3 / 3,
        "predictive": 2 * t * (m * m * batch                            # A = L^-1 K_zx
                               + 3 * (m + 1) * m * batch                # [m | L_S]^T A and its two gradients
                               + m * m * batch + m ** 3                 # Cholesky backward: dA A^T, Phi L^-1
                               + m * m * (m + batch)),                  # L^-T [Phi L^-1 | dA]
        "adam": 10 * n_parameters,
    }
    return {"steps": steps, "per_epoch": {k: v * steps for k, v in per_step.items()},
            "total": sum(per_step.values()) * steps}


def test_rmse(model: EffectModel, grid: np.ndarray, truth: np.ndarray) -> float:
    return float(np.sqrt(np.mean((model.predict(grid).mean - truth) ** 2)))


def first_round_difference(grid: np.ndarray) -> float:
    """Largest |difference| of the predicted means [m] after one round from the same start: the implementations
    compute the same model (later rounds drift apart only by float rounding, amplified by training)."""
    means = []
    for elbo in IMPLEMENTATIONS:
        model = model_with_data(1000, elbo)
        model.train_round()
        means.append(model.predict(grid).mean)
    return float(np.abs(means[0] - means[1]).max())


def bench_accuracy(rounds: int, fixed_n: int, growth: tuple[int, int], seeds) -> dict:
    """Test-grid RMSE after `rounds` rounds, per implementation and seed: (a) on `fixed_n` random samples; (b)
    starting from growth[0] samples and adding growth[1] new random samples before every round."""
    grid = TASK.grid(TEST_GRID)
    truth = smooth_effect(grid)
    results = {"mean_predictor_rmse": None, "fixed": {}, "growing": {}, "test_points": len(grid),
               "first_round_max_abs_mean_difference_m": first_round_difference(grid)}
    for elbo in IMPLEMENTATIONS:
        fixed, growing, wall = [], [], []
        for seed in seeds:
            rng = np.random.default_rng(100 + seed)
            raw = TASK.sample(fixed_n, rng)
            results["mean_predictor_rmse"] = float(np.sqrt(np.mean((truth - smooth_effect(raw).mean(0)) ** 2)))
            model = EffectModel(TASK, ModelConfig(elbo=elbo, seed=seed))
            model.add(raw, smooth_effect(raw))
            start = time.perf_counter()
            for _ in range(rounds):
                model.train_round()
            wall.append(time.perf_counter() - start)
            fixed.append(test_rmse(model, grid, truth))

            model = EffectModel(TASK, ModelConfig(elbo=elbo, seed=seed))
            first, step = growth
            raw = TASK.sample(first + step * rounds, rng)
            model.add(raw[:first], smooth_effect(raw[:first]))
            for r in range(rounds):
                new = raw[first + r * step:first + (r + 1) * step]
                model.add(new, smooth_effect(new))
                model.train_round()
            growing.append(test_rmse(model, grid, truth))
        results["fixed"][elbo] = {"rmse": fixed, "mean": float(np.mean(fixed)), "train_s": float(np.sum(wall))}
        results["growing"][elbo] = {"rmse": growing, "mean": float(np.mean(growing))}
    return results


def print_report(report: dict) -> None:
    rounds = report["round"]
    print(f"\ntraining round (one epoch over min(n, m_train={report['config']['m_train']}) samples, "
          f"batch {report['config']['batch_size']}), ms: median / p90")
    print(f"{'n':>6} | {'fused':>17} | {'gpytorch':>17} | {'speed-up':>8} | {'fused / FLOP limit':>18}")
    for n in report["sizes"]:
        f, g = rounds[f"fused/n={n}"], rounds[f"gpytorch/n={n}"]
        ratio = report["flops"][str(n)]["measured_over_limit"]
        print(f"{n:>6} | {f['median_ms']:7.1f} / {f['p90_ms']:7.1f} | {g['median_ms']:7.1f} / {g['p90_ms']:7.1f} | "
              f"{g['median_ms'] / f['median_ms']:7.1f}x | {ratio:17.0f}x")
    p = report["predict"]
    print(f"\npredict {PREDICT_CANDIDATES} candidates, ms: fused {p['fused']['median_ms']:.2f} / "
          f"{p['fused']['p90_ms']:.2f}, gpytorch {p['gpytorch']['median_ms']:.2f} / {p['gpytorch']['p90_ms']:.2f}")
    print(f"matmul peak (1 thread, float32): {report['peak_gflops']:.1f} GFLOP/s")
    acc = report["accuracy"]
    print(f"\ntest RMSE [mm] on the {acc['test_points']}-point grid after {report['accuracy_rounds']} rounds "
          f"(mean predictor: {acc['mean_predictor_rmse'] * 1e3:.2f} mm)")
    print(f"  after one round from the same start, predicted means differ by at most "
          f"{acc['first_round_max_abs_mean_difference_m'] * 1e3:.4f} mm")
    for scenario in ("fixed", "growing"):
        row = "  ".join(f"{elbo}: {acc[scenario][elbo]['mean'] * 1e3:.3f} "
                        f"({', '.join(f'{r * 1e3:.3f}' for r in acc[scenario][elbo]['rmse'])})"
                        for elbo in IMPLEMENTATIONS)
        print(f"  {scenario:8s} {row}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="few sizes, repeats, rounds and seeds (smoke run)")
    parser.add_argument("--out", type=Path, default=Path("results/bench_learner.json"))
    args = parser.parse_args()
    torch.set_num_threads(1)
    config = ModelConfig()
    sizes = (100, 2000) if args.quick else ROUND_SIZES
    repeats = {"fused": 5, "gpytorch": 2} if args.quick else {"fused": 30, "gpytorch": 5}
    accuracy_rounds = 5 if args.quick else 30
    seeds = (0,) if args.quick else (0, 1, 2, 3, 4)

    load_before = os.getloadavg()[0]
    peak = measured_peak_flops()
    report = {
        "machine": {"platform": platform.platform(), "processor": platform.processor(), "cpus": os.cpu_count(),
                    "torch": torch.__version__, "threads": torch.get_num_threads(), "load_1min_start": load_before},
        "config": {"batch_size": config.batch_size, "m_train": config.m_train, "n_inducing": config.n_inducing,
                   "hidden_sizes": list(config.hidden_sizes)},
        "sizes": list(sizes),
        "peak_gflops": peak / 1e9,
        "round": bench_rounds(sizes, repeats, warmup=2),
        "predict": bench_predict(repeats=20 if args.quick else 200),
        "accuracy_rounds": accuracy_rounds,
        "accuracy": bench_accuracy(accuracy_rounds, fixed_n=1000, growth=(50, 50), seeds=seeds),
    }
    report["flops"] = {}
    for n in sizes:
        flops = epoch_flops(n, config)
        limit_ms = flops["total"] / peak * 1e3
        report["flops"][str(n)] = {**flops, "limit_ms": limit_ms,
                                   "measured_over_limit": report["round"][f"fused/n={n}"]["median_ms"] / limit_ms}
    report["machine"]["load_1min_end"] = os.getloadavg()[0]
    print_report(report)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2))
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
