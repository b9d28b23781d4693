"""A smooth synthetic effect with a known truth, for checking the model's accuracy in tests and benchmarks.

The push simulation's effect map is rough near walls (a 0.1 mm input change moves effects by millimetres there),
so model accuracy and speed are measured on this smooth stand-in, over a task space shaped like the real one.
"""
from __future__ import annotations

import numpy as np

from musel_ros.world.config import push_task_space

TASK = push_task_space((-np.pi / 3, np.pi / 3),
                       np.array([[0.45, -0.2], [0.75, -0.2], [0.75, 0.1], [0.6, 0.2], [0.45, 0.2]]), note="")


def smooth_effect(raw: np.ndarray) -> np.ndarray:
    """A smooth push-like effect [m]: the push direction scaled by a position-dependent factor."""
    alpha, x, y = np.asarray(raw).T
    (_, x0, y0), (_, x1, y1) = TASK.lower, TASK.upper
    u, v = (x - x0) / (x1 - x0), (y - y0) / (y1 - y0)
    return np.column_stack([0.2 * np.cos(alpha) * (0.6 + 0.4 * np.sin(np.pi * u)),
                            0.2 * np.sin(alpha) * (0.6 + 0.4 * np.cos(np.pi * v)) + 0.05 * (u - 0.5)])
