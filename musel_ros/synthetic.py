"""A smooth synthetic effect with a known truth, for checking the model's accuracy in tests and benchmarks.

The push simulation's effect map is rough near walls (a 0.1 mm input change moves effects by millimetres there),
so model accuracy and speed are measured on this smooth stand-in, over a task space shaped like the real one.
"""
from __future__ import annotations

import numpy as np

from musel_ros.task import TaskSpace

TASK = TaskSpace(alpha_range=(-np.pi / 3, np.pi / 3),
                 polygon=np.array([[0.45, -0.2], [0.75, -0.2], [0.75, 0.1], [0.6, 0.2], [0.45, 0.2]]))


def smooth_effect(raw: np.ndarray) -> np.ndarray:
    """A smooth push-like effect [m]: the push direction scaled by a position-dependent factor."""
    alpha, x, y = np.asarray(raw).T
    b = TASK.bounds
    u, v = (x - b[0]) / (b[1] - b[0]), (y - b[2]) / (b[3] - b[2])
    return np.column_stack([0.2 * np.cos(alpha) * (0.6 + 0.4 * np.sin(np.pi * u)),
                            0.2 * np.sin(alpha) * (0.6 + 0.4 * np.cos(np.pi * v)) + 0.05 * (u - 0.5)])
