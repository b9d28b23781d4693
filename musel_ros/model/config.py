"""Settings of the learner's models, without torch: the learner node's parameters and a run's record read them.

`model` names the family (musel_ros.model.family); the other settings belong to one family each (FAMILY_SETTINGS)
or to all, and a setting of another family than the one chosen is refused, so that a misspelt plan fails at once
instead of running a model that ignores it."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from musel_ros.settings import setting

NOISE_FLOOR = 1e-4                    # lower bound of the likelihood noise variance (gpytorch's default), scaled units
JITTER_GROWTH = 10.0                  # each retry after a failed Cholesky multiplies the diagonal jitter by this
ELBO_IMPLEMENTATIONS = ("fused", "gpytorch")
SIGMA_SOURCES = ("predictive", "latent")
SVDKL, EXACT_GP, AUTO, DEFAULT = "svdkl", "exact_gp", "auto", "default"
FAMILIES = (SVDKL, EXACT_GP, AUTO)
PAPER_TASKS = ("one_sphere", "two_sphere")  # the tasks whose default model is the paper's SVDKL
KERNELS = ("matern52", "rbf")
# The settings that only one family reads (the rest: every family); auto reads them all.
FAMILY_SETTINGS = {
    SVDKL: ("hidden_sizes", "n_inducing", "learning_rate", "m_train", "batch_size", "elbo", "cholesky_jitter"),
    EXACT_GP: ("kernel", "exact_noise_floor", "refit_growth", "refit_iterations", "fit_max_samples",
               "exact_max_samples", "fourier_features"),
    AUTO: ("auto_every", "auto_window", "auto_min_scored", "auto_exact_max", "auto_kernels"),
}
NOT_READ_BY_AUTO = ("kernel",)  # auto's exact GPs take their kernels from auto_kernels


@dataclass(frozen=True)
class ModelConfig:
    """The model family and its settings; the SVDKL's defaults are the paper's (Sec. 4.1) where it gives them.

    batch_size=64 is our choice (the paper gives none). Each Adam step costs about the same at 64 or 256 samples (the
    cost is per tensor operation), so fewer, larger batches would be faster per round, but at the fixed lr a round
    then makes less progress: with batch 128 the test RMSE after 30 rounds over 2000 samples was about twice that
    with 64. With the fused objective a round over m_train=2000 samples (32 steps of 64) fits its 50 ms budget.
    """

    model: str = setting(DEFAULT, f"model family: {' | '.join(FAMILIES)}, or {DEFAULT}: {SVDKL} on the paper's "
                                  f"tasks ({', '.join(PAPER_TASKS)}), {AUTO} on every other (docs/MODEL.md)")
    hidden_sizes: tuple[int, ...] = setting((32, 64, 32), "MLP widths after the 4-d input (the last: feature dim)")
    n_inducing: int = setting(20, "M: inducing points per output GP, learned in feature space")
    learning_rate: float = setting(5e-3, "Adam learning rate")
    m_train: int = setting(2000, "samples per training round: the least-trained ones")
    batch_size: int = setting(64, "minibatch size within a round's epoch")
    effect_scale: float = setting(0.0, "one scale for every effect, in their unit (targets are divided by it inside "
                                       "the model); 0: each effect's own, from the task or the test grid "
                                       "(musel_ros.model.scales)")
    initial_noise_std: float = setting(0.0, "likelihood noise std per output at initialisation, in the effects' "
                                            "unit; 0: a tenth of each effect's scale")
    cholesky_jitter: float = setting(1e-4, "added to diag K_zz before its Cholesky (gpytorch's float32 default)")
    jitter_retries: int = setting(3, f"after a failed Cholesky, retries, each with {JITTER_GROWTH:g}x the jitter")
    elbo: str = setting("fused", "fused: hand-written ELBO and gradient; gpytorch: VariationalELBO and autograd")
    # Sec. 3.3: "We take the std output of SVDKL for input x ..., denoted sigma(x), as the total uncertainty": the
    # predictive std of y (latent variance plus likelihood noise). latent reads it as the std of f alone.
    sigma_source: str = setting("predictive", f"sigma(x): {' | '.join(SIGMA_SOURCES)} (predictive: latent + "
                                              "likelihood noise, the paper's total uncertainty; latent: f only)")
    kernel: str = setting("matern52", f"exact_gp: ARD kernel, {' | '.join(KERNELS)}")
    exact_noise_floor: float = setting(1e-6, "exact_gp: lower bound of the noise variance per effect, in units of "
                                             "the effect's scale squared (1e-6: a std of 0.1 % of the scale)")
    refit_growth: float = setting(0.1, "exact_gp: refit the hyperparameters when the training set has grown by "
                                       "this share since the last fit (in between: posterior updates)")
    refit_iterations: int = setting(50, "exact_gp: most L-BFGS iterations of one hyperparameter fit")
    fit_max_samples: int = setting(500, "exact_gp: a fit of the hyperparameters sees at most this many samples, "
                                        "evenly spread over the conditioning set (bounds its n^3 cost)")
    exact_max_samples: int = setting(4000, "exact_gp: the GP conditions on at most the latest this many samples "
                                           "(bounds its n^3 time and n^2 memory)")
    fourier_features: int = setting(256, "exact_gp: random Fourier features per effect that stand for its kernel "
                                         "in LCMD and BAIT")
    auto_kernels: tuple[str, ...] = setting(KERNELS, "auto: one exact GP per kernel of this list competes with "
                                                     "the SVDKL")
    auto_every: int = setting(10, "auto: rounds between two decisions")
    auto_window: int = setting(50, "auto: a family's score is its error on the latest this many experiences, "
                                   "each predicted before any family learned it")
    auto_min_scored: int = setting(10, "auto: scored experiences before the first decision (until then: exact_gp)")
    auto_exact_max: int = setting(1500, "auto: above this many samples exact_gp is no longer offered (its refits "
                                        "grow as n^3; scripts/bench/bench_families.py)")
    seed: int = setting(0, "seed of the initial weights, inducing points, tie-breaking and minibatch order")

    def group_key(self) -> ModelConfig:
        """What models must share to train as one group (musel_ros.model.group): every setting but the seed and
        the reading of sigma, which only post-processes a prediction."""
        return dataclasses.replace(self, seed=0, sigma_source="predictive")

    def __post_init__(self):
        object.__setattr__(self, "hidden_sizes", tuple(int(h) for h in self.hidden_sizes))
        if not self.hidden_sizes or min(self.hidden_sizes) < 1:
            raise ValueError(f"hidden_sizes must be positive layer widths, got {self.hidden_sizes}")
        for name in ("n_inducing", "m_train", "batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        for name in ("learning_rate", "cholesky_jitter"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        for name in ("effect_scale", "initial_noise_std"):
            if not (math.isfinite(getattr(self, name)) and getattr(self, name) >= 0):
                raise ValueError(f"{name} must be >= 0 (0: from each effect's scale), got {getattr(self, name)}")
        if self.effect_scale > 0 and self.initial_noise_std > 0 and \
                (self.initial_noise_std / self.effect_scale) ** 2 <= NOISE_FLOOR:
            raise ValueError(f"initial_noise_std must exceed {math.sqrt(NOISE_FLOOR) * self.effect_scale:.3g} "
                             f"(the noise floor at effect_scale={self.effect_scale}), got {self.initial_noise_std}")
        if self.jitter_retries < 0:
            raise ValueError(f"jitter_retries must be >= 0, got {self.jitter_retries}")
        if self.sigma_source not in SIGMA_SOURCES:
            raise ValueError(f"sigma_source must be one of {', '.join(SIGMA_SOURCES)}, got {self.sigma_source!r}")
        if self.elbo not in ELBO_IMPLEMENTATIONS:
            raise ValueError(f"elbo must be one of {ELBO_IMPLEMENTATIONS}, got {self.elbo!r}")
        if self.model not in (*FAMILIES, DEFAULT):
            raise ValueError(f"model must be one of {', '.join((*FAMILIES, DEFAULT))}, got {self.model!r}")
        if self.kernel not in KERNELS:
            raise ValueError(f"kernel must be one of {', '.join(KERNELS)}, got {self.kernel!r}")
        if not (0 < self.exact_noise_floor < 1e-2):
            raise ValueError(f"exact_noise_floor must be in (0, 0.01) (scaled variance), got {self.exact_noise_floor}")
        if not self.refit_growth >= 0:
            raise ValueError(f"refit_growth must be >= 0 (0: refit every round), got {self.refit_growth}")
        for name in ("refit_iterations", "fit_max_samples", "exact_max_samples", "fourier_features", "auto_every", "auto_window",
                     "auto_min_scored"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.auto_exact_max < 0:
            raise ValueError(f"auto_exact_max must be >= 0 (0: never exact_gp), got {self.auto_exact_max}")
        object.__setattr__(self, "auto_kernels", tuple(self.auto_kernels))
        if not set(self.auto_kernels) <= set(KERNELS) or len(set(self.auto_kernels)) != len(self.auto_kernels):
            raise ValueError(f"auto_kernels must be distinct kernels of {', '.join(KERNELS)}, got "
                             f"{','.join(self.auto_kernels)}")
        if self.model in FAMILIES:
            self.check_applies()

    def check_applies(self) -> None:
        """ValueError naming a setting changed from its default that the chosen family does not read."""
        defaults = ModelConfig()
        unread = NOT_READ_BY_AUTO if self.model == AUTO else \
            [name for family, names in FAMILY_SETTINGS.items() if family != self.model for name in names]
        for name in unread:
            if getattr(self, name) != getattr(defaults, name):
                owner = next(family for family, names in FAMILY_SETTINGS.items() if name in names)
                hint = " (auto's exact GPs take auto_kernels)" if self.model == AUTO else ""
                raise ValueError(f"setting {name} applies to model {owner}, not to {self.model}{hint}")

    def for_task(self, task_name: str) -> ModelConfig:
        """This config with `model` resolved for the task (default: svdkl on the paper's tasks, else auto); its
        settings then checked against that family."""
        if self.model != DEFAULT:
            return self
        resolved = dataclasses.replace(self, model=SVDKL if task_name in PAPER_TASKS else AUTO)
        resolved.check_applies()
        return resolved
