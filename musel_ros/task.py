"""The task's input space: push angle range and the allowed region of the sphere's initial position.

Every node agrees on this description (the sim node serves it), so that candidates are sampled only where the
robot can push, and every caller encodes inputs the same way (paper Sec. 4.1: x = (sin a, cos a, pos_x, pos_y)).
Raw inputs are rows of (alpha [rad], pos_x [m], pos_y [m]).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

INPUT_DIM = 3    # raw input: alpha, pos_x, pos_y
ENCODED_DIM = 4  # model input: sin alpha, cos alpha, x and y on the unit box
EFFECT_DIM = 2   # effect: dx, dy


class InvalidInputError(ValueError):
    """An input that the task cannot execute; the message names the value and the valid range."""


def as_rows(values, width: int, name: str, columns: str, error: type[ValueError] = ValueError) -> np.ndarray:
    """values as an N x width float array of finite numbers, N >= 1 (one row may be 1-d), or `error` saying what
    is wrong: not numbers, the shape, empty, or the first row that is not finite."""
    try:
        arr = np.asarray(values, dtype=float)
    except (TypeError, ValueError) as exc:
        raise error(f"{name} must be numbers: {exc}") from None
    if arr.ndim == 1 and arr.size == width:
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != width:
        raise error(f"{name} must have shape (n, {width}) as rows of {columns}, got shape {arr.shape}")
    if len(arr) == 0:
        raise error(f"{name} are empty: at least one row of {columns} is needed")
    finite = np.isfinite(arr).all(axis=1)
    if not finite.all():
        row = int(np.argmin(finite))
        raise error(f"{name} row {row} is not finite (NaN or inf): {arr[row].tolist()}")
    return arr


@dataclass(frozen=True, eq=False)
class TaskSpace:
    """Alpha range x a convex polygon of allowed (x, y), minus keep-out disks.

    Args:
        alpha_range: (alpha_min, alpha_max) [rad].
        polygon: V x 2 vertices, counter-clockwise [m].
        excluded_disks: D x 3 rows (cx, cy, radius) [m]; positions inside a disk are not allowed.
    """

    alpha_range: tuple[float, float]
    polygon: np.ndarray
    excluded_disks: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))

    def __post_init__(self):
        polygon = np.asarray(self.polygon, dtype=float).reshape(-1, 2)
        disks = np.asarray(self.excluded_disks, dtype=float).reshape(-1, 3)
        if len(polygon) < 3:
            raise ValueError(f"the allowed region needs at least 3 vertices, got {len(polygon)}")
        edges = np.roll(polygon, -1, axis=0) - polygon
        cross = edges[:, 0] * np.roll(edges, -1, axis=0)[:, 1] - edges[:, 1] * np.roll(edges, -1, axis=0)[:, 0]
        if np.any(cross <= 0):
            raise ValueError("the allowed region must be a convex polygon with counter-clockwise vertices")
        object.__setattr__(self, "polygon", polygon)
        object.__setattr__(self, "excluded_disks", disks)
        object.__setattr__(self, "alpha_range", (float(self.alpha_range[0]), float(self.alpha_range[1])))

    def __eq__(self, other) -> bool:
        return (isinstance(other, TaskSpace) and self.alpha_range == other.alpha_range
                and np.array_equal(self.polygon, other.polygon)
                and np.array_equal(self.excluded_disks, other.excluded_disks))

    __hash__ = None  # mutable numpy fields

    @property
    def bounds(self) -> np.ndarray:
        """Bounding box of the region: (x_min, x_max, y_min, y_max) [m]."""
        lo, hi = self.polygon.min(axis=0), self.polygon.max(axis=0)
        return np.array([lo[0], hi[0], lo[1], hi[1]])

    @property
    def lower(self) -> np.ndarray:
        """Lower corner of the raw input box (alpha, x, y)."""
        return np.array([self.alpha_range[0], self.bounds[0], self.bounds[2]])

    @property
    def upper(self) -> np.ndarray:
        """Upper corner of the raw input box (alpha, x, y)."""
        return np.array([self.alpha_range[1], self.bounds[1], self.bounds[3]])

    def position_allowed(self, xy: np.ndarray) -> np.ndarray:
        """N x 2 positions -> N booleans: inside the polygon (boundary included) and outside every disk."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        edges = np.roll(self.polygon, -1, axis=0) - self.polygon            # V x 2
        rel = xy[:, None, :] - self.polygon[None, :, :]                     # N x V x 2
        inside = np.all(edges[None, :, 0] * rel[..., 1] - edges[None, :, 1] * rel[..., 0] >= 0, axis=1)
        for cx, cy, radius in self.excluded_disks:
            inside &= np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) > radius
        return inside

    def contains(self, raw: np.ndarray) -> np.ndarray:
        """N x 3 raw inputs -> N booleans: alpha in range and position allowed."""
        raw = np.asarray(raw, dtype=float).reshape(-1, INPUT_DIM)
        alpha_ok = (raw[:, 0] >= self.alpha_range[0]) & (raw[:, 0] <= self.alpha_range[1])
        return alpha_ok & self.position_allowed(raw[:, 1:])

    def validate(self, raw) -> np.ndarray:
        """Return raw inputs as an N x 3 float array, or raise InvalidInputError naming the first bad value."""
        arr = as_rows(raw, INPUT_DIM, "inputs", "(alpha, pos_x, pos_y)", InvalidInputError)
        where = (lambda row: f"row {row}: ") if len(arr) > 1 else (lambda row: "")
        a_lo, a_hi = self.alpha_range
        bad_alpha = (arr[:, 0] < a_lo) | (arr[:, 0] > a_hi)
        if bad_alpha.any():
            row = int(np.argmax(bad_alpha))
            raise InvalidInputError(
                f"{where(row)}alpha={arr[row, 0]:.6g} rad is outside the valid range [{a_lo:.6g}, {a_hi:.6g}] rad")
        bad_pos = ~self.position_allowed(arr[:, 1:])
        if bad_pos.any():
            row = int(np.argmax(bad_pos))
            raise InvalidInputError(f"{where(row)}{self.describe_position_error(arr[row, 1:])}")
        return arr

    def describe_position_error(self, xy: np.ndarray) -> str:
        """Say why a position is not allowed, naming the region."""
        x, y = float(xy[0]), float(xy[1])
        for cx, cy, radius in self.excluded_disks:
            if np.hypot(x - cx, y - cy) <= radius:
                return (f"position ({x:.4f}, {y:.4f}) m overlaps the second sphere: it must be more than "
                        f"{radius:.4f} m from ({cx:.4f}, {cy:.4f})")
        b = self.bounds
        return (f"position ({x:.4f}, {y:.4f}) m is outside the allowed region (x in [{b[0]:.4f}, {b[1]:.4f}], "
                f"y in [{b[2]:.4f}, {b[3]:.4f}] m, minus the corner cut off by the diagonal wall)")

    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """n i.i.d. uniform raw inputs over the allowed input space (rejection sampling on the bounding box)."""
        out = np.empty((0, INPUT_DIM))
        while len(out) < n:
            batch = rng.uniform(self.lower, self.upper, size=(max(2 * (n - len(out)), 16), INPUT_DIM))
            out = np.concatenate([out, batch[self.contains(batch)]])
        return out[:n]

    def encode(self, raw: np.ndarray, unit_box: bool = True) -> np.ndarray:
        """N x 3 raw inputs -> N x 4 model inputs (sin a, cos a, x and y scaled to [0, 1] over the bounds); with
        unit_box=False the positions stay in metres (the paper's x, Sec. 4.1)."""
        raw = np.asarray(raw, dtype=float).reshape(-1, INPUT_DIM)
        if not unit_box:
            return np.column_stack([np.sin(raw[:, 0]), np.cos(raw[:, 0]), raw[:, 1], raw[:, 2]])
        b = self.bounds
        return np.column_stack([
            np.sin(raw[:, 0]), np.cos(raw[:, 0]),
            (raw[:, 1] - b[0]) / (b[1] - b[0]),
            (raw[:, 2] - b[2]) / (b[3] - b[2]),
        ])

    def grid(self, shape: tuple[int, int, int]) -> np.ndarray:
        """Regular (alpha, x, y) grid with the given points per axis over the input box, outside points dropped."""
        axes = [np.linspace(lo, hi, n) for lo, hi, n in zip(self.lower, self.upper, shape)]
        mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, INPUT_DIM)
        return mesh[self.contains(mesh)]
