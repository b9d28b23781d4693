"""exp, log and sqrt of CPU tensors without MKL's Vector Mathematics library (VML), for the same bits on every CPU.

torch computes exp, log and sqrt of float tensors on the CPU (also sin, cos, tan, tanh, erf, ...; not softplus,
sigmoid, rsqrt or the products) by calling VML (vmsExp, vmsLn, vmsSqrt, vmdSqrt), whatever ATEN_CPU_CAPABILITY
says, and VML picks its kernels by the CPU it finds. Its results are not IEEE's: torch.sqrt gives another value
than the correctly rounded square root for 1.3 % of float64 inputs on an AMD EPYC, and another set again when the
CPU's approximate instructions are emulated (docs/REPRODUCIBILITY.md). On the model's path (the RBF kernel's exp,
the ELBO's logs, Adam's square roots) that made the same seed train another model on an Intel and an AMD CPU.

numpy computes the same functions with IEEE's sqrt and glibc's libm, both pinned to code every x86-64 CPU runs
(musel_ros/numerics.py), so these functions give the same bits on any of them. tests/test_fingerprint.py checks
that a run calls VML not once. Each works in place on the tensor's own memory (CPU tensors only, any strides).
"""
from __future__ import annotations

import numpy as np
import torch


def _array(tensor: torch.Tensor) -> np.ndarray:
    """The tensor's memory as an ndarray (shared: writing it writes the tensor)."""
    return tensor.detach().numpy()


def exp_(tensor: torch.Tensor) -> torch.Tensor:
    """tensor.exp_() without VML."""
    values = _array(tensor)
    np.exp(values, out=values)
    return tensor


def log(tensor: torch.Tensor) -> torch.Tensor:
    """tensor.log() without VML (a new tensor)."""
    return torch.from_numpy(np.log(_array(tensor)))


def sqrt(tensor: torch.Tensor) -> torch.Tensor:
    """tensor.sqrt() without VML (a new tensor), correctly rounded."""
    return torch.from_numpy(np.sqrt(_array(tensor)))
