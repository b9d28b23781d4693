"""A task's input and effect spaces, described generically, so that any effect-prediction task plugs into the graph.

Every node agrees on this description (the task's node serves it: sim_node for the push tasks, or your robot's
node, examples/), so that candidates are sampled only where the robot can act, and every caller encodes inputs the
same way. An input dimension is an angle (encoded as sin and cos: the paper's x = (sin a, cos a, pos_x, pos_y),
Sec. 4.1) or linear (scaled to [0, 1] over its bounds); raw inputs are rows in the order of the dimensions. An
optional allowed region restricts two named linear dimensions to a convex polygon minus keep-out disks (the push
tasks: where the pusher clears every wall). Effects are rows of named dimensions.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from musel_ros.records import ExecutionRecord

ANGLE, LINEAR = "angle", "linear"
KINDS = (ANGLE, LINEAR)
RESERVED_NAMES = ("iteration", "strategy", "sigma", "min_distance", "learning_progress", "utility", "settled",
                  "train_time", "select_time", "push_time", "input", "effect", "failed", "failure",
                  "attempt")  # columns of a logged experience row


def execute_timeout(rows: int, execution_time_s: float, margin_s: float) -> float:
    """Seconds to wait for the execution of `rows` inputs by a task whose one execution may take execution_time_s
    (0: not said) [s]: margin_s (the graph's call timeout: transport, the node's queue) plus each row's time."""
    return margin_s + rows * execution_time_s


def checked_execution_time(value) -> float:
    """A task's execution_time_s as a float, or ValueError: it must be a finite time >= 0."""
    value = float(value)
    if not (np.isfinite(value) and value >= 0):
        raise ValueError(f"execution_time_s must be a finite time >= 0 [s] (0: not said), got {value}")
    return value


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


@dataclass(frozen=True)
class InputDimension:
    """One input of the task: name, unit, kind (angle or linear) and its range [lower, upper]."""

    name: str
    unit: str
    kind: str
    lower: float
    upper: float

    def __post_init__(self):
        if not self.name or not self.name.replace("_", "a").isalnum():
            raise ValueError(f"an input dimension's name is letters, digits and _, got {self.name!r}")
        if self.kind not in KINDS:
            raise ValueError(f"input {self.name}: kind must be one of {', '.join(KINDS)}, got {self.kind!r}")
        if not (np.isfinite(self.lower) and np.isfinite(self.upper) and self.lower < self.upper):
            raise ValueError(f"input {self.name}: needs finite bounds lower < upper, got [{self.lower}, {self.upper}]")
        object.__setattr__(self, "lower", float(self.lower))
        object.__setattr__(self, "upper", float(self.upper))


@dataclass(frozen=True)
class EffectDimension:
    """One effect output of the task: name, unit and, optionally, its typical size in that unit (about its spread
    over the task space; the model divides the effect by it, musel_ros.model.scales). 0: not declared, and the run
    measures it on the test grid."""

    name: str
    unit: str
    scale: float = 0.0

    def __post_init__(self):
        if not self.name or not self.name.replace("_", "a").isalnum():
            raise ValueError(f"an effect dimension's name is letters, digits and _, got {self.name!r}")
        if not (np.isfinite(self.scale) and self.scale >= 0):
            raise ValueError(f"effect {self.name}: scale must be a finite size >= 0 (0: not declared), "
                             f"got {self.scale}")
        object.__setattr__(self, "scale", float(self.scale))


@dataclass(frozen=True, eq=False)
class Region:
    """Allowed values of two linear input dimensions: a convex polygon (counter-clockwise V x 2 vertices) minus
    keep-out disks (D x 3 rows cx, cy, radius). note and keep_out_note say what they are in error messages."""

    dims: tuple[str, str]
    polygon: np.ndarray
    excluded_disks: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    note: str = ""
    keep_out_note: str = "a keep-out disk"

    def __post_init__(self):
        polygon = np.asarray(self.polygon, dtype=float).reshape(-1, 2)
        disks = np.asarray(self.excluded_disks, dtype=float).reshape(-1, 3)
        if len(polygon) < 3:
            raise ValueError(f"the allowed region needs at least 3 vertices, got {len(polygon)}")
        edges = np.roll(polygon, -1, axis=0) - polygon
        cross = edges[:, 0] * np.roll(edges, -1, axis=0)[:, 1] - edges[:, 1] * np.roll(edges, -1, axis=0)[:, 0]
        if np.any(cross <= 0):
            raise ValueError("the allowed region must be a convex polygon with counter-clockwise vertices")
        object.__setattr__(self, "dims", tuple(self.dims))
        object.__setattr__(self, "polygon", polygon)
        object.__setattr__(self, "excluded_disks", disks)

    def __eq__(self, other) -> bool:
        return (isinstance(other, Region) and self.dims == other.dims and np.array_equal(self.polygon, other.polygon)
                and np.array_equal(self.excluded_disks, other.excluded_disks))

    __hash__ = None  # mutable numpy fields

    @property
    def bounds(self) -> np.ndarray:
        """Bounding box of the polygon: (a_min, a_max, b_min, b_max) over the two dimensions."""
        lo, hi = self.polygon.min(axis=0), self.polygon.max(axis=0)
        return np.array([lo[0], hi[0], lo[1], hi[1]])

    def allows(self, xy: np.ndarray) -> np.ndarray:
        """N x 2 points -> N booleans: inside the polygon (boundary included) and outside every disk."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        edges = np.roll(self.polygon, -1, axis=0) - self.polygon            # V x 2
        rel = xy[:, None, :] - self.polygon[None, :, :]                     # N x V x 2
        inside = np.all(edges[None, :, 0] * rel[..., 1] - edges[None, :, 1] * rel[..., 0] >= 0, axis=1)
        for cx, cy, radius in self.excluded_disks:
            inside &= np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) > radius
        return inside


@dataclass(frozen=True, eq=False)
class TaskSpace:
    """The inputs (each with its range), the optional allowed region over two of them, and the effects.

    Args:
        inputs: the input dimensions, in the order of a raw input row.
        effects: the effect dimensions, in the order of an effect row.
        region: restricts two linear inputs (by name); their bounds must be the polygon's bounding box.
    """

    inputs: tuple[InputDimension, ...]
    effects: tuple[EffectDimension, ...]
    region: Region | None = None

    def __post_init__(self):
        object.__setattr__(self, "inputs", tuple(self.inputs))
        object.__setattr__(self, "effects", tuple(self.effects))
        if not self.inputs or not self.effects:
            raise ValueError("a task needs at least one input and one effect dimension")
        for kind, names in (("input", self.input_names), ("effect", self.effect_names)):
            if len(set(names)) != len(names):
                raise ValueError(f"{kind} dimension names must be distinct, got {list(names)}")
        taken = [n for n in self.input_names if n in RESERVED_NAMES or (n.startswith("enc") and n[3:].isdigit())]
        if taken:
            raise ValueError(f"input names {taken} are taken by the run log's own columns ({', '.join(RESERVED_NAMES)}, "
                             "enc<i>)")
        if self.region is not None:
            for name in self.region.dims:
                if name not in self.input_names or self.inputs[self.input_names.index(name)].kind != LINEAR:
                    raise ValueError(f"the allowed region is over linear inputs; {name!r} is not one of "
                                     f"{[d.name for d in self.inputs if d.kind == LINEAR]}")
            box = np.concatenate([self.region.polygon.min(axis=0), self.region.polygon.max(axis=0)])
            bounds = np.array([self.inputs[i].lower for i in self.region_index] +
                              [self.inputs[i].upper for i in self.region_index])
            if not np.array_equal(box, bounds):
                raise ValueError(f"the bounds of {self.region.dims} must be the allowed polygon's bounding box "
                                 f"{box.tolist()}, got {bounds.tolist()}")

    def __eq__(self, other) -> bool:
        return (isinstance(other, TaskSpace) and self.inputs == other.inputs and self.effects == other.effects
                and self.region == other.region)

    __hash__ = None

    # -- sizes and names -----------------------------------------------------------------------------------------
    @property
    def input_names(self) -> tuple[str, ...]:
        return tuple(d.name for d in self.inputs)

    @property
    def effect_names(self) -> tuple[str, ...]:
        return tuple(d.name for d in self.effects)

    @property
    def input_dim(self) -> int:
        return len(self.inputs)

    @property
    def effect_dim(self) -> int:
        return len(self.effects)

    @property
    def encoded_dim(self) -> int:
        """Model inputs: two per angle (sin, cos), one per linear input."""
        return sum(2 if d.kind == ANGLE else 1 for d in self.inputs)

    @property
    def region_index(self) -> tuple[int, int]:
        """Columns of the region's two dimensions in a raw row."""
        return tuple(self.input_names.index(name) for name in self.region.dims)

    @property
    def lower(self) -> np.ndarray:
        """Lower corner of the raw input box."""
        return np.array([d.lower for d in self.inputs])

    @property
    def upper(self) -> np.ndarray:
        """Upper corner of the raw input box."""
        return np.array([d.upper for d in self.inputs])

    @property
    def columns(self) -> str:
        """'(alpha [rad], pos_x [m], ...)': what a raw row holds, for messages."""
        return "(" + ", ".join(f"{d.name} [{d.unit}]" if d.unit else d.name for d in self.inputs) + ")"

    # -- membership ----------------------------------------------------------------------------------------------
    def contains(self, raw: np.ndarray) -> np.ndarray:
        """N raw rows -> N booleans: every input in its range and the region (if any) allows the row."""
        raw = np.asarray(raw, dtype=float).reshape(-1, self.input_dim)
        ok = np.all((raw >= self.lower) & (raw <= self.upper), axis=1)
        if self.region is not None:
            ok &= self.region.allows(raw[:, list(self.region_index)])
        return ok

    def validate(self, raw) -> np.ndarray:
        """Return raw inputs as an N x input_dim float array, or raise InvalidInputError naming the first bad
        value."""
        arr = as_rows(raw, self.input_dim, "inputs", self.columns, InvalidInputError)
        where = (lambda row: f"row {row}: ") if len(arr) > 1 else (lambda row: "")
        in_region = self.region_index if self.region is not None else ()
        for j, d in enumerate(self.inputs):
            if j in in_region:
                continue  # the region's message below names its bounds
            bad = (arr[:, j] < d.lower) | (arr[:, j] > d.upper)
            if bad.any():
                row = int(np.argmax(bad))
                raise InvalidInputError(f"{where(row)}{d.name}={arr[row, j]:.6g} {d.unit} is outside the valid "
                                        f"range [{d.lower:.6g}, {d.upper:.6g}] {d.unit}")
        if self.region is not None:
            bad = ~self.region.allows(arr[:, list(self.region_index)])
            if bad.any():
                row = int(np.argmax(bad))
                raise InvalidInputError(f"{where(row)}{self.describe_region_error(arr[row])}")
        return arr

    def describe_region_error(self, row: np.ndarray) -> str:
        """Say why a row's region dimensions are not allowed, naming the region."""
        (i, j), region = self.region_index, self.region
        a, b, unit = self.inputs[i], self.inputs[j], self.inputs[i].unit
        x, y = float(row[i]), float(row[j])
        where = f"({a.name}, {b.name}) = ({x:.4f}, {y:.4f}) {unit}"
        for cx, cy, radius in region.excluded_disks:
            if np.hypot(x - cx, y - cy) <= radius:
                return (f"{where} overlaps {region.keep_out_note}: it must be more than {radius:.4f} {unit} from "
                        f"({cx:.4f}, {cy:.4f})")
        note = f", {region.note}" if region.note else ""
        return (f"{where} is outside the allowed region ({a.name} in [{a.lower:.4f}, {a.upper:.4f}], {b.name} in "
                f"[{b.lower:.4f}, {b.upper:.4f}] {unit}{note})")

    # -- sampling, encoding, grids ---------------------------------------------------------------------------------
    def sample(self, n: int, rng: np.random.Generator) -> np.ndarray:
        """n i.i.d. uniform raw inputs over the allowed input space (rejection sampling on the bounding box)."""
        out = np.empty((0, self.input_dim))
        while len(out) < n:
            batch = rng.uniform(self.lower, self.upper, size=(max(2 * (n - len(out)), 16), self.input_dim))
            out = np.concatenate([out, batch[self.contains(batch)]])
        return out[:n]

    def encode(self, raw: np.ndarray, unit_box: bool = True) -> np.ndarray:
        """N raw rows -> N x encoded_dim model inputs: sin and cos of each angle, each linear input scaled to [0, 1]
        over its bounds; with unit_box=False the linear inputs stay in their units (the paper's x, Sec. 4.1)."""
        raw = np.asarray(raw, dtype=float).reshape(-1, self.input_dim)
        columns = []
        for j, d in enumerate(self.inputs):
            if d.kind == ANGLE:
                columns += [np.sin(raw[:, j]), np.cos(raw[:, j])]
            else:
                columns.append((raw[:, j] - d.lower) / (d.upper - d.lower) if unit_box else raw[:, j])
        return np.column_stack(columns)

    def grid(self, shape: tuple[int, ...]) -> np.ndarray:
        """Regular grid with the given points per input over the input box, points outside the region dropped."""
        if len(shape) != self.input_dim:
            raise ValueError(f"a grid of this task has {self.input_dim} point counts {self.columns}, got {list(shape)}")
        axes = [np.linspace(lo, hi, n) for lo, hi, n in zip(self.lower, self.upper, shape)]
        mesh = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, self.input_dim)
        return mesh[self.contains(mesh)]

    # -- plain description (run records, checkpoints, the DescribeTask service) ---------------------------------------
    def description(self) -> dict:
        """The whole space as plain data (YAML- and torch.save-able); TaskSpace.from_description inverts it."""
        region = None
        if self.region is not None:
            region = {"dims": list(self.region.dims), "polygon": self.region.polygon.tolist(),
                      "excluded_disks": self.region.excluded_disks.tolist(), "note": self.region.note,
                      "keep_out_note": self.region.keep_out_note}
        return {"inputs": [vars(d).copy() for d in self.inputs], "effects": [vars(d).copy() for d in self.effects],
                "region": region}

    @classmethod
    def from_description(cls, description: dict) -> "TaskSpace":
        region = description.get("region")
        return cls(tuple(InputDimension(**d) for d in description["inputs"]),
                   tuple(EffectDimension(**d) for d in description["effects"]),
                   Region(dims=tuple(region["dims"]), polygon=region["polygon"], excluded_disks=region["excluded_disks"],
                          note=region.get("note", ""), keep_out_note=region.get("keep_out_note", "a keep-out disk"))
                   if region else None)


class Task(Protocol):
    """What executes inputs: the push worlds (musel_ros.world.push.PushWorld), or your robot (docs/PLUG_IN.md,
    examples/planar_arm.py). Optionally also `test_grid`: points per input dimension of its test grid, and
    `execution_time_s`: the longest one execution may take [s] (execute_timeout)."""

    name: str
    task_space: TaskSpace

    def config_hash(self) -> str: ...       # equal hash, equal effects (keys cached test grids)
    def execute(self, raw: np.ndarray) -> ExecutionRecord: ...  # every row validated before the first runs
    def close(self) -> None: ...
