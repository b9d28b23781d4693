"""LCMD, BAIT, MaxDet and k-means++: batch selection in the learner's deep-kernel feature space through their authors' library,
bmdal_reg (Holzmüller, Zaverkin, Kästner & Steinwart 2023, "A Framework and Benchmark for Deep Batch Active
Learning for Regression", JMLR 24(164); bmdal_reg.bmdal.algorithms.select_batch), not rewritten.

- LCMD ("largest cluster maximum distance", theirs): in TP mode (sel_with_train=True, the library's default for
  its distance-based methods and the mode of their recommended LCMD-TP): the training points are cluster centres
  from the start; each pick is the point farthest from its centre in the largest cluster.
- BAIT (Ash et al. 2021, as they adapt it to regression; their "BAIT-F-P"): P mode with the posterior
  transformation ('train', [sigma, None]), sigma = BAIT_SIGMA = 0.1, the posterior noise of their benchmark
  (bmdal_reg.run_experiments.get_bmdal_configs, post_sigma) for standardised outputs; overselection factor 1 (F).
- MaxDet (greedy maximisation of the determinant of the batch's posterior kernel matrix): their
  "maxdet-p_linear_train", P mode with the same posterior transformation and maxdet_sigma = BAIT_SIGMA.
- k-means++ (seeding of k-means: each pick drawn with probability proportional to its squared distance to the
  nearest centre): their "kmeanspp-tp_linear", TP mode. It draws from torch's global generator: a selection seeds
  it from the request's Generator inside a private scope (torch.random.fork_rng), so the picks follow the request's
  seed and the global generator is left alone.

The base kernel (a reading; say it, since the paper's models are plain MLPs with a linear output layer): their
recommended 'grad' and 'll' kernels take gradients of a scalar network output with respect to its linear layers.
The learner here has no output layer: its MLP maps inputs to the feature space, where one GP per effect (an RBF
kernel) takes over. The kernel closest to 'll' (the linear kernel on the last layer's inputs) is therefore the
library's 'linear' kernel on the learned features phi(x) (EffectModel.features), which is what the GPs see. No
random sketch ('rp') is needed at 32 features, so a selection is deterministic. On the exact-GP family the features
are random Fourier features of its fitted kernels (ExactGPModel.features), whose linear kernel approximates the
sum of the effects' kernels: the same reading, the family's own kernel.
"""
from __future__ import annotations

import threading

import numpy as np
import torch

# bmdal_reg 3.0.2, its latest release, still spells infinity np.Inf, an alias numpy 2.0 removed (this project pins
# numpy 2): its selection methods fail on the first pick without it. The alias is restored for it, and only that.
if "Inf" not in vars(np):
    np.Inf = np.inf

from bmdal_reg.bmdal.algorithms import select_batch  # noqa: E402 (after the alias it needs)
from bmdal_reg.bmdal.feature_data import TensorFeatureData  # noqa: E402

BAIT_SIGMA = 0.1
CONFIGS: dict[str, dict] = {  # one per musel_ros.selection.strategies.KERNEL_BATCH
    "lcmd": dict(selection_method="lcmd", sel_with_train=True, kernel_transforms=[]),
    "bait": dict(selection_method="bait", sel_with_train=False, overselection_factor=1.0,
                 kernel_transforms=[("train", [BAIT_SIGMA, None])]),
    "maxdet": dict(selection_method="maxdet", sel_with_train=False, maxdet_sigma=BAIT_SIGMA,
                   kernel_transforms=[("train", [BAIT_SIGMA, None])]),
    "kmeanspp": dict(selection_method="kmeanspp", sel_with_train=True, kernel_transforms=[]),
}
RANDOMISED = {"kmeanspp"}  # draw from torch's generator (seeded per selection)
_GLOBAL_TORCH_RNG = threading.Lock()  # the runs of a lockstep group select in threads: one fork at a time


def kernel_batch(strategy: str, k: int, candidate_features: np.ndarray, train_features: np.ndarray,
                 rng: np.random.Generator) -> np.ndarray:
    """The k candidates (indices, in the library's order of selection) that the strategy picks, given the
    features of the C candidates (C x F) and of the N training inputs (N x F); rng seeds a randomised method's
    draws (and is not drawn from by the others)."""
    n = len(candidate_features)
    if not 1 <= k <= n:
        raise ValueError(f"k must be in [1, {n}] for {n} candidates, got {k}")
    data = {"train": TensorFeatureData(torch.as_tensor(np.asarray(train_features, dtype=float))),
            "pool": TensorFeatureData(torch.as_tensor(np.asarray(candidate_features, dtype=float)))}
    # The linear base kernel reads the features from `data`; the library builds one kernel per model it is given,
    # and uses the model itself only for its 'grad', 'll' and NNGP/NTK kernels: one model, the identity.
    # verbosity 0: at 1 the library prints "Added 256 train samples to selection" into every run's log, per pick.
    def select():
        picks, _ = select_batch(batch_size=k, models=[torch.nn.Identity()], data=data, y_train=None,
                                base_kernel="linear", allow_float64=True, verbosity=0, **CONFIGS[strategy])
        return picks.numpy().astype(int)

    if strategy not in RANDOMISED:
        return select()
    seed = int(rng.integers(2 ** 62))
    with _GLOBAL_TORCH_RNG, torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        return select()
