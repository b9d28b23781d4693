"""Stationary ARD kernels of the exact-GP family, differentiable and without MKL's vector math (VML).

gpytorch's MaternKernel and RBFKernel compute exp and sqrt with torch, which calls VML on the CPU, whose results
depend on the CPU it finds (musel_ros.model.elementwise says why that breaks "same seed, same bits"). Here the
kernels are functions of the squared scaled distance r^2 whose values and slopes come from numpy (IEEE sqrt,
glibc's pinned libm); the marginal likelihood's gradient is assembled from the slopes by hand
(musel_ros.model.exact_gp), so a hyperparameter fit calls VML not once. Writing the Matern kernel as a function of
r^2 also keeps its slope finite on the diagonal (r = 0), where d sqrt(r^2)/d r^2 is not:

  Matern 5/2:  k(r) = (1 + a r + a^2 r^2 / 3) exp(-a r),  a = sqrt(5);   dk/d(r^2) = -(a^2 / 6)(1 + a r) exp(-a r)
  RBF:         k(r) = exp(-r^2 / 2);                                      dk/d(r^2) = -k / 2

with r^2 = sum_d ((x_d - x'_d) / l_d)^2 (one lengthscale l_d per input dimension: ARD), times an outputscale s.
gpytorch's kernels with the same hyperparameters are the reference the tests compare with.

Random Fourier features (Rahimi & Recht 2007) give the batch selectors LCMD and BAIT a finite feature map of the
fitted kernel: phi(x) = sqrt(2 s / F) cos(W x + b), with the rows of W drawn from the kernel's spectral density
(a Gaussian for the RBF, a Student t with 2 nu = 5 degrees of freedom for Matern 5/2; Rasmussen & Williams 2006,
eq. 4.15), scaled by 1 / l, so that phi(x) . phi(x') -> k(x, x') as F grows.
"""
from __future__ import annotations

import math

import numpy as np
import torch

MATERN52, RBF = "matern52", "rbf"
KERNELS = (MATERN52, RBF)
_A = math.sqrt(5.0)
MATERN_DOF = 5.0  # 2 nu of Matern 5/2: its spectral density is a Student t with this many degrees of freedom


def profile(kernel: str, r2: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(k(r), dk/d(r^2)) of the unit-outputscale kernel at squared scaled distances r2 (module docstring's
    formulas), computed with numpy: no VML."""
    r2 = np.maximum(r2.numpy(), 0.0)
    if kernel == MATERN52:
        r = np.sqrt(r2)
        decay = np.exp(-_A * r)
        return torch.from_numpy((1.0 + _A * r + (_A ** 2 / 3.0) * r2) * decay), \
            torch.from_numpy((-(_A ** 2) / 6.0) * (1.0 + _A * r) * decay)
    value = np.exp(-0.5 * r2)
    return torch.from_numpy(value), torch.from_numpy(-0.5 * value)


def positive(log_values: torch.Tensor) -> torch.Tensor:
    """exp of log-parameters without VML."""
    return torch.from_numpy(np.exp(log_values.numpy()))


def log_diagonal_sum(factor: torch.Tensor) -> torch.Tensor:
    """E: the sum of the log of each Cholesky factor's diagonal (half the log-determinant), without VML."""
    return torch.from_numpy(np.log(torch.diagonal(factor, dim1=-2, dim2=-1).numpy()).sum(-1))


def squared_distance(x1: torch.Tensor, x2: torch.Tensor | None, lengthscale: torch.Tensor) -> torch.Tensor:
    """E x N1 x N2 squared distances of the rows of x1 (N1 x D) and x2 (N2 x D; None: x1 itself, whose diagonal is
    then exactly 0) scaled by the lengthscales (E x D, one row per output GP): |z1|^2 + |z2|^2 - 2 z1 z2^T, at
    N1 x N2 memory, clamped at 0 against rounding."""
    z1 = x1.unsqueeze(0) / lengthscale.unsqueeze(1)           # E x N1 x D
    z2 = z1 if x2 is None else x2.unsqueeze(0) / lengthscale.unsqueeze(1)
    r2 = (z1 * z1).sum(-1).unsqueeze(-1) + (z2 * z2).sum(-1).unsqueeze(-2) - 2.0 * z1 @ z2.mT
    r2 = r2.clamp_min(0.0)
    if x2 is None:
        r2 = r2 * (1.0 - torch.eye(len(x1), dtype=r2.dtype))
    return r2


def covariance(kernel: str, x1: torch.Tensor, x2: torch.Tensor | None, lengthscale: torch.Tensor,
               outputscale: torch.Tensor) -> torch.Tensor:
    """E x N1 x N2 prior covariance s_e k(r_e) of each output GP e between the rows of x1 and x2 (None: x1)."""
    return outputscale[:, None, None] * profile(kernel, squared_distance(x1, x2, lengthscale))[0]


def fourier_basis(kernel: str, n_features: int, dim: int, outputs: int, rng: np.random.Generator
                  ) -> tuple[np.ndarray, np.ndarray]:
    """The fixed random part of the random Fourier features: E x F x D spectral draws of unit lengthscale and E x F
    phases in [0, 2 pi). The features of fitted hyperparameters are `fourier_features` of them."""
    draws = rng.standard_normal((outputs, n_features, dim))
    if kernel == MATERN52:  # a Student t: a Gaussian over sqrt(chi^2 / dof)
        draws = draws / np.sqrt(rng.chisquare(MATERN_DOF, size=(outputs, n_features, 1)) / MATERN_DOF)
    return draws, rng.uniform(0.0, 2.0 * np.pi, size=(outputs, n_features))


def fourier_features(x: np.ndarray, basis: tuple[np.ndarray, np.ndarray], lengthscale: np.ndarray,
                     outputscale: np.ndarray) -> np.ndarray:
    """N x (E F) features phi(x) (module docstring) of the E output GPs side by side, so that phi(x) . phi(x')
    approximates the sum over the outputs of their kernels s_e k_e(x, x')."""
    draws, phases = basis
    n_features = draws.shape[1]
    blocks = []
    for e in range(len(draws)):
        projection = np.asarray(x, dtype=float) @ (draws[e] / lengthscale[e]).T + phases[e]
        blocks.append(np.sqrt(2.0 * outputscale[e] / n_features) * np.cos(projection))
    return np.concatenate(blocks, axis=1)
