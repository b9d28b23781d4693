"""The kernel-batch peers (musel_ros.selection.kernel_batch): what a run's selection picks is what bmdal_reg's
select_batch picks for the same model and data, configured as its authors recommend (LCMD-TP; BAIT-F-P and
MaxDet-P with the posterior on the training set; k-means++-TP under the same torch seed), on the model's own
feature map."""
import numpy as np
import pytest
import torch

import musel_ros.selection.kernel_batch  # noqa: F401 (first: bmdal_reg needs the np.Inf alias it restores)
from bmdal_reg.bmdal.algorithms import select_batch
from bmdal_reg.bmdal.feature_data import TensorFeatureData

from musel_ros.run.in_process import InProcessBackend
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld

RECOMMENDED = {"lcmd": dict(selection_method="lcmd", sel_with_train=True, kernel_transforms=[]),
               "bait": dict(selection_method="bait", sel_with_train=False, kernel_transforms=[("train", [0.1, None])]),
               "maxdet": dict(selection_method="maxdet", sel_with_train=False, maxdet_sigma=0.1,
                              kernel_transforms=[("train", [0.1, None])]),
               "kmeanspp": dict(selection_method="kmeanspp", sel_with_train=True, kernel_transforms=[])}


@pytest.fixture(scope="module")
def backend():
    """A learner with 40 pushes of the one-sphere world and two training rounds."""
    world = PushWorld(WorldConfig())
    backend = InProcessBackend(world)
    raw = world.task_space.sample(40, np.random.default_rng(5))
    backend.add(raw, world.execute(raw).effects)
    backend.train()
    backend.train()
    yield backend
    backend.close()


def features_through_the_mlp(backend, raw):
    """The MLP's output at raw inputs, through its own nn.Linear layers (another path than EffectModel.features)."""
    mlp = backend.model.modules()[0]
    encoded = torch.tensor(backend.task_space.encode(raw), dtype=torch.float32)
    with torch.no_grad():
        return mlp(encoded).double()


@pytest.mark.parametrize("strategy", RECOMMENDED)
def test_a_runs_picks_are_the_librarys_for_the_same_model_and_data(backend, strategy):
    seed, k, m_cand = 11, 6, 300
    pending = backend.selector.begin(strategy, m_cand, k, seed, backend.rounds, backend.model.inputs,
                                     backend.model.training_errors(), backend.model.effects)
    data = {"train": TensorFeatureData(features_through_the_mlp(backend, backend.model.inputs)),
            "pool": TensorFeatureData(features_through_the_mlp(backend, pending.candidates))}
    torch.manual_seed(int(pending.rng.integers(2 ** 62)))  # k-means++ draws from torch's generator, so seeded
    expected, _ = select_batch(batch_size=k, models=[torch.nn.Identity()], data=data, y_train=None,
                               base_kernel="linear", allow_float64=True, **RECOMMENDED[strategy])
    record = backend.select(strategy, m_cand, k, seed)
    np.testing.assert_array_equal(record.inputs, pending.candidates[expected.numpy()])
    assert len({tuple(row) for row in record.inputs}) == k


def test_kmeanspp_follows_the_requests_seed_and_leaves_torchs_generator_alone(backend):
    torch.manual_seed(0)
    before = torch.random.get_rng_state()
    first, again, other = (backend.select("kmeanspp", 300, 6, seed).inputs for seed in (3, 3, 4))
    assert torch.equal(torch.random.get_rng_state(), before)
    np.testing.assert_array_equal(first, again)
    assert not np.array_equal(first, other)


def test_the_kernel_batch_peers_choose_differently_from_each_other_and_from_random(backend):
    picks = {s: backend.select(s, 300, 6, 3).inputs for s in (*RECOMMENDED, "random")}
    assert len({p.tobytes() for p in picks.values()}) == len(picks)
