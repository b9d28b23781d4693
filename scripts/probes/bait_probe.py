#!/usr/bin/env python3
"""Why BAIT ranks where it does (issue 35, docs/FIELD.md "BAIT and GSy explained"): the published ordering random <
BAIT, LCMD reproduced on a small regression problem with bmdal_reg's own training loop, then the same problem with
this project's learner and kernel-batch selection, and the readings that differ between the two.

The problem: Friedman #1 (scikit-learn's make_friedman1: 10 inputs uniform in [0, 1], 5 of them used, Gaussian
noise), a pool of 3000, a validation set of 300 and a test set of 2000; 128 random initial labels, then 6 batches of
128 selected from the pool (896 labels at the end), seeds 0..SEEDS-1.

library   bmdal_reg's loop (their train.ModelTrainer's steps): create_tabular_model (2 x 512 ReLU, their
          get_bmdal_configs hyperparameters), fit_model from scratch after every batch (256 epochs, early stopping
          on the validation set), select_batch with their recommended kernels: grad with a random sketch of 512
          (LCMD-TP, BAIT-F-P with the posterior on the training set, sigma 0.1); and BAIT on the 'll' kernel of a
          network whose last hidden layer is 32 wide (the width of this project's feature space).
ours      this project's SVDKL (musel_ros.model.EffectModel, its defaults: a 32-d feature space), trained on as in a
          run (rounds continue after every batch), selecting with musel_ros.selection.kernel_batch on its features
          as the strategies do (linear kernel on the 32 features, posterior noise sigma 0.1), and BAIT on the
          learner's own model: random Fourier features (512 per effect) of the SVDKL's RBF kernels over those
          features, with the posterior noise its likelihood's (the noise std of the scaled effects).

Reported: the test RMSE after the last batch and the mean log RMSE over the 7 evaluations (the JMLR paper's
metric), each strategy against random paired by seed (scipy.stats.ttest_rel).

push      on the one-sphere task itself (its paper test grid as data, held-out pushes as candidates): the SVDKL
          trained on n random pushes (n = 100, 300, 1000, 3000); what BAIT's posterior kernel k_post(x, x) = k(x, x) -
          k(x, X) (K + sigma^2 I)^-1 k(X, x) says of the candidates on the linear kernel of the 32 features (what
          `bait` selects with, sigma 0.1) and on the GP kernels' Fourier features (sigma the learner's noise std),
          against the learner's own latent variance
          (Spearman over the candidates), how much of the prior variance is left (median ratio), and the feature
          spectrum's effective dimension (sum l)^2 / sum l^2 (of the Gram matrix the linear kernel uses, and
          centred).

Writes results/bait_probe.json and results/bait_probe.png.

Usage: .venv/bin/python scripts/probes/bait_probe.py [--seeds 5] [--workers 2] [--out results/bait_probe.json]
"""
from __future__ import annotations

import argparse
import concurrent.futures
import contextlib
import io
import json
import time
from pathlib import Path

import numpy as np
import torch
from scipy import stats
from sklearn.datasets import make_friedman1

import musel_ros.selection.kernel_batch as kb  # first: bmdal_reg needs the np.Inf alias it restores
from bmdal_reg.bmdal.algorithms import select_batch
from bmdal_reg.bmdal.feature_data import TensorFeatureData
from bmdal_reg.data import DictDataset
from bmdal_reg.models import create_tabular_model
from bmdal_reg.train import fit_model
from musel_ros.model.config import ModelConfig
from musel_ros.model.effect_model import EffectModel
from musel_ros.model.stationary import RBF, fourier_basis, fourier_features
from musel_ros.task import LINEAR, EffectDimension, InputDimension, TaskSpace
from musel_ros.world import test_grid as test_grids
from musel_ros.world.config import WorldConfig

N_POOL, N_VALID, N_TEST = 3000, 300, 2000
N_INIT, BATCH, STEPS = 128, 128, 6
NOISE = 0.5
INPUTS = 10
LIBRARY = dict(lr=0.375, weight_gain=0.2, bias_gain=0.2, n_epochs=256, batch_size=256)  # get_bmdal_configs
POST_SIGMA = 0.1
RFF_FEATURES = 512
ROUNDS_PER_BATCH = 100
LIBRARY_STRATEGIES = {
    "random": None,
    "lcmd": dict(selection_method="lcmd", sel_with_train=True, base_kernel="grad", kernel_transforms=[("rp", [512])]),
    "bait": dict(selection_method="bait", sel_with_train=False, overselection_factor=1.0, base_kernel="grad",
                 kernel_transforms=[("rp", [512]), ("train", [POST_SIGMA, None])]),
    "bait-ll-32": dict(selection_method="bait", sel_with_train=False, overselection_factor=1.0, base_kernel="ll",
                       kernel_transforms=[("train", [POST_SIGMA, None])], hidden_sizes=[512, 32]),
}
OURS_STRATEGIES = ("random", "lcmd", "bait", "bait-gp-kernel")
PUSH_SIZES, PUSH_CANDIDATES, PUSH_ROUNDS = (100, 300, 1000, 3000), 500, 150


def problem(seed: int):
    x, y = make_friedman1(N_POOL + N_VALID + N_TEST, n_features=INPUTS, noise=NOISE, random_state=seed)
    cut = np.cumsum([N_POOL, N_VALID])
    return np.split(x, cut), np.split(y, cut)


def rmse(predicted, y) -> float:
    return float(np.sqrt(np.mean((np.ravel(predicted) - np.ravel(y)) ** 2)))


def library_run(strategy: str, seed: int) -> list[float]:
    """bmdal_reg's own loop: standardised, soft-clipped inputs and standardised outputs as their benchmark
    preprocesses them, a network trained from scratch after every batch, select_batch on it."""
    (pool, valid, test), (y_pool, y_valid, y_test) = problem(seed)
    config = LIBRARY_STRATEGIES[strategy] or {}
    hidden = config.get("hidden_sizes", [512, 512])
    mean, std = pool.mean(0), pool.std(0)
    y_mean, y_std = y_pool.mean(), y_pool.std()
    x = torch.as_tensor(5 * np.tanh(0.2 * (np.concatenate([pool, valid, test]) - mean) / std), dtype=torch.float32)
    y = torch.as_tensor((np.concatenate([y_pool, y_valid, y_test]) - y_mean) / y_std, dtype=torch.float32)[:, None]
    data = DictDataset({"X": x, "y": y})
    valid_idx = torch.arange(N_POOL, N_POOL + N_VALID)
    test_idx = torch.arange(N_POOL + N_VALID, len(x))
    rng = np.random.default_rng(seed)
    labelled = rng.choice(N_POOL, N_INIT, replace=False)
    errors = []
    for step in range(STEPS + 1):
        torch.manual_seed(seed * 100 + step)
        model = create_tabular_model(n_models=1, n_features=INPUTS, hidden_sizes=hidden,
                                     weight_gain=LIBRARY["weight_gain"], bias_gain=LIBRARY["bias_gain"])
        with contextlib.redirect_stdout(io.StringIO()):  # it prints a dot per epoch
            fit_model(model, data, 1, torch.as_tensor(labelled), valid_idx, n_epochs=LIBRARY["n_epochs"],
                      batch_size=LIBRARY["batch_size"], lr=LIBRARY["lr"])
        with torch.no_grad():
            errors.append(rmse(model(x[test_idx][None])[0].numpy() * y_std + y_mean, y_test))
        if step == STEPS:
            return errors
        rest = np.setdiff1d(np.arange(N_POOL), labelled)
        if config:
            settings = {k: v for k, v in config.items() if k != "hidden_sizes"}
            picks, _ = select_batch(batch_size=BATCH, models=[model.get_single_model(0)],
                                    data={"train": TensorFeatureData(x[labelled]), "pool": TensorFeatureData(x[rest])},
                                    y_train=y[labelled], allow_float64=True, verbosity=0, **settings)
            new = rest[picks.numpy()]
        else:
            new = rng.choice(rest, BATCH, replace=False)
        labelled = np.concatenate([labelled, new])


def gp_kernel_features(model: EffectModel, raw: np.ndarray, basis) -> np.ndarray:
    """Random Fourier features of the SVDKL's own kernels (an RBF per effect over the MLP features): their linear
    kernel approximates the sum of the effects' GP kernels."""
    gp = model.modules()[1].covar_module
    lengthscale = gp.base_kernel.lengthscale.detach().double().numpy().reshape(-1, 1)
    outputscale = gp.outputscale.detach().double().numpy().reshape(-1)
    features = model.features(raw)
    return fourier_features(features, basis, np.broadcast_to(lengthscale, (len(outputscale), features.shape[1])),
                            outputscale)


def own_noise_std(model: EffectModel) -> float:
    """The learner's noise std in its scaled units (the mean over the effects' variances)."""
    return float(np.sqrt(model.modules()[2].task_noises.detach().double().mean()))


def bait(candidates: np.ndarray, train: np.ndarray, sigma: float) -> np.ndarray:
    """BAIT-F-P as kernel_batch runs it, on given features with posterior noise sigma."""
    config = {**kb.CONFIGS["bait"], "kernel_transforms": [("train", [sigma, None])], "bait_sigma": sigma}
    picks, _ = select_batch(batch_size=BATCH, models=[torch.nn.Identity()], y_train=None, base_kernel="linear",
                            data={"train": TensorFeatureData(torch.as_tensor(train)),
                                  "pool": TensorFeatureData(torch.as_tensor(candidates))},
                            allow_float64=True, verbosity=0, **config)
    return picks.numpy()


def ours_run(strategy: str, seed: int) -> list[float]:
    """This project's learner on the same problem, trained on as a run trains, selecting as its strategies do."""
    (pool, _, test), (y_pool, _, y_test) = problem(seed)
    space = TaskSpace(inputs=tuple(InputDimension(f"x{i}", "1", LINEAR, 0.0, 1.0) for i in range(INPUTS)),
                      effects=(EffectDimension("y", "1", scale=float(y_pool.std())),))
    config = ModelConfig(seed=seed)
    model = EffectModel(space, config)
    basis = fourier_basis(RBF, RFF_FEATURES, config.hidden_sizes[-1], 1, np.random.default_rng(seed))
    rng = np.random.default_rng(seed)
    labelled = rng.choice(N_POOL, N_INIT, replace=False)
    model.add(pool[labelled], y_pool[labelled, None])
    errors = []
    for step in range(STEPS + 1):
        for _ in range(ROUNDS_PER_BATCH):
            model.train_round()
        errors.append(rmse(model.predict(test).mean, y_test))
        if step == STEPS:
            return errors
        rest = np.setdiff1d(np.arange(N_POOL), labelled)
        if strategy == "random":
            new = rng.choice(rest, BATCH, replace=False)
        elif strategy == "bait-gp-kernel":
            new = rest[bait(gp_kernel_features(model, pool[rest], basis), gp_kernel_features(model, pool[labelled],
                                                                                           basis), own_noise_std(model))]
        else:
            new = rest[kb.kernel_batch(strategy, BATCH, model.features(pool[rest]), model.features(pool[labelled]),
                                       rng)]
        model.add(pool[new], y_pool[new, None])
        labelled = np.concatenate([labelled, new])


def posterior_variance(candidates: np.ndarray, train: np.ndarray, sigma: float) -> np.ndarray:
    """k_post(x, x) of the linear kernel on the features, posterior on the training set with noise sigma^2
    (bmdal_reg's ('train', [sigma, None]) transformation): phi^T (I + Phi^T Phi / sigma^2)^-1 phi."""
    precision = np.eye(train.shape[1]) + train.T @ train / sigma ** 2
    return np.einsum("ij,ji->i", candidates, np.linalg.solve(precision, candidates.T))


def effective_dimension(features: np.ndarray) -> float:
    eigenvalues = np.linalg.eigvalsh(features.T @ features)
    return float(eigenvalues.sum() ** 2 / np.square(eigenvalues).sum())


def push_diagnostic(seed: int) -> list[dict]:
    """What BAIT's kernel says of the push task's candidates as the SVDKL learns (module docstring, `push`)."""
    world = WorldConfig()
    grid = test_grids.load_or_create(world, test_grids.PAPER_GRID_SHAPES[world.task], workers=2, progress=False)
    order = np.random.default_rng(seed).permutation(len(grid.inputs))
    candidates = grid.inputs[order[:PUSH_CANDIDATES]]
    config = ModelConfig(seed=seed)
    model = EffectModel(world.task_space(), config)
    basis = fourier_basis(RBF, RFF_FEATURES, config.hidden_sizes[-1], world.task_space().effect_dim,
                          np.random.default_rng(seed))
    rows = []
    for n in PUSH_SIZES:
        new = order[PUSH_CANDIDATES + model.n_samples:PUSH_CANDIDATES + n]
        model.add(grid.inputs[new], grid.effects[new])
        for _ in range(PUSH_ROUNDS):
            model.train_round()
        train = model.inputs
        joint = model.joint_covariance(candidates)
        latent = np.diagonal(joint.latent, axis1=1, axis2=2).sum(0)
        row = {"n": n, "test_rmse_mm": 1e3 * rmse(model.predict(candidates).mean, grid.effects[order[:PUSH_CANDIDATES]])}
        views = (("linear_32", model.features, POST_SIGMA),
                 ("gp_kernel_rff", lambda raw: gp_kernel_features(model, raw, basis), own_noise_std(model)))
        for name, of, sigma in views:
            phi_c, phi_t = of(candidates), of(train)
            posterior = posterior_variance(phi_c, phi_t, sigma)
            row[name] = {"spearman_with_latent_variance": float(stats.spearmanr(posterior, latent).statistic),
                         "median_left_of_prior": float(np.median(posterior / np.einsum("ij,ij->i", phi_c, phi_c))),
                         "effective_dimension": effective_dimension(phi_t),
                         "effective_dimension_centred": effective_dimension(phi_t - phi_t.mean(0)), "sigma": sigma}
        rows.append(row)
        print(f"push n={n}: {row}", flush=True)
    return rows


def compare(errors: dict[str, list[list[float]]]) -> dict:
    """Per strategy: mean final RMSE and mean log RMSE over the evaluations, and each against random paired by
    seed (t-test over the seeds)."""
    out = {}
    final = {s: np.array([e[-1] for e in runs]) for s, runs in errors.items()}
    log_mean = {s: np.array([np.mean(np.log(e)) for e in runs]) for s, runs in errors.items()}
    for s in errors:
        row = {"final_rmse": float(final[s].mean()), "final_rmse_sem": float(stats.sem(final[s])),
               "mean_log_rmse": float(log_mean[s].mean()), "seeds": len(final[s])}
        if s != "random":
            row["final_vs_random_p"] = float(stats.ttest_rel(final[s], final["random"]).pvalue)
            row["log_vs_random_p"] = float(stats.ttest_rel(log_mean[s], log_mean["random"]).pvalue)
            row["final_vs_random"] = float((final[s] - final["random"]).mean())
        out[s] = row
    return out


def plot(report: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = N_INIT + BATCH * np.arange(STEPS + 1)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, loop in zip(axes, ("library", "ours")):
        for strategy, runs in report[loop]["errors"].items():
            ax.plot(labels, np.exp(np.mean(np.log(runs), axis=0)), marker="o", label=strategy)
        ax.set(title=f"{loop} loop, Friedman #1 ({report['seeds']} seeds)", xlabel="labels",
               ylabel="test RMSE (geometric mean)", yscale="log")
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


RUNS = {"library": (LIBRARY_STRATEGIES, library_run), "ours": (OURS_STRATEGIES, ours_run)}


def one_run(loop: str, strategy: str, seed: int) -> list[float]:
    torch.set_num_threads(1)
    return RUNS[loop][1](strategy, seed)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2, help="processes running the runs side by side")
    parser.add_argument("--out", type=Path, default=Path("results/bait_probe.json"))
    args = parser.parse_args()
    started = time.time()
    report = {"problem": f"make_friedman1(n_features={INPUTS}, noise={NOISE}), pool {N_POOL}, valid {N_VALID}, "
                         f"test {N_TEST}; {N_INIT} initial labels, {STEPS} batches of {BATCH}",
              "seeds": args.seeds}
    jobs = [(loop, strategy, seed) for loop, (strategies, _) in RUNS.items() for strategy in strategies
            for seed in range(args.seeds)]
    results = {}
    with concurrent.futures.ProcessPoolExecutor(args.workers) as pool:
        futures = {pool.submit(one_run, *job): job for job in jobs}
        for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
            job = futures[future]
            results[job] = future.result()
            print(f"[{done}/{len(jobs)}] {job[0]:7} {job[1]:15} seed {job[2]}: final RMSE {results[job][-1]:.3f} "
                  f"({time.time() - started:.0f} s)", flush=True)
    for loop, (strategies, _) in RUNS.items():
        errors = {s: [results[(loop, s, seed)] for seed in range(args.seeds)] for s in strategies}
        report[loop] = {"errors": errors, "summary": compare(errors)}
    torch.set_num_threads(1)
    report["push"] = push_diagnostic(0)
    report["wall_s"] = round(time.time() - started, 1)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=1) + "\n")
    plot(report, args.out.with_suffix(".png"))
    for loop in ("library", "ours"):
        for strategy, row in report[loop]["summary"].items():
            versus = "" if strategy == "random" else \
                f"  vs random {row['final_vs_random']:+.3f} (p {row['final_vs_random_p']:.3g}; log-mean p " \
                f"{row['log_vs_random_p']:.3g})"
            print(f"{loop:7} {strategy:15} final RMSE {row['final_rmse']:.3f} ± {row['final_rmse_sem']:.3f}, "
                  f"mean log RMSE {row['mean_log_rmse']:.3f}{versus}")
    print(f"wrote {args.out} and {args.out.with_suffix('.png')}")


if __name__ == "__main__":
    main()
