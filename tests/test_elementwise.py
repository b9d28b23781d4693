"""musel_ros.model.elementwise against independent facts: IEEE's correctly rounded square root (Python's math.sqrt
in double precision; rounding that to single precision is exact for sqrt) and libm's double-precision exp and log."""
import math

import numpy as np
import pytest
import torch

from musel_ros.model import elementwise

N = 20_000


@pytest.fixture
def positive():
    return torch.from_numpy(np.random.default_rng(0).uniform(1e-3, 1e3, N))


@pytest.mark.parametrize("dtype", [torch.float32, torch.float64])
def test_sqrt_is_correctly_rounded(positive, dtype):
    values = positive.to(dtype)
    exact = np.array([math.sqrt(v) for v in values.tolist()], dtype=values.numpy().dtype)
    assert np.array_equal(elementwise.sqrt(values).numpy(), exact)


def ulps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs(a - b) / np.spacing(np.abs(b).astype(a.dtype))


def test_exp_is_in_place_on_strided_views_and_within_an_ulp():
    base = torch.from_numpy(np.random.default_rng(1).uniform(-30.0, 5.0, (4, 50))).to(torch.float32)
    view = base[:, ::2]  # a strided view: the kernel's exp works on slices of a larger tensor
    expected = np.array([[math.exp(v) for v in row] for row in view.tolist()], dtype=np.float64)
    untouched = base[:, 1::2].clone()
    assert elementwise.exp_(view) is view
    assert ulps(base[:, ::2].numpy(), expected).max() <= 1.0
    assert torch.equal(base[:, 1::2], untouched)


def test_log_is_within_an_ulp(positive):
    values = positive.to(torch.float32)
    expected = np.array([math.log(v) for v in values.tolist()])
    result = elementwise.log(values)
    assert result.dtype == torch.float32 and ulps(result.numpy(), expected).max() <= 1.0
