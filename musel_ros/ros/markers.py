"""A run as visualization_msgs/MarkerArray, in frame `world`, for Foxglove's 3D panel (or RViz), live and in the log.

Three topics, so that a viewer seeking in a log (it shows the latest message of each topic) still draws everything:
- names.SCENE_TOPIC, once per log segment: the table, the walls, the allowed region of sphere positions (its
  outline, and the second sphere's keep-out disk).
- names.MARKERS_TOPIC, every iteration: the first RunConfig.marker_candidates candidates as short lines along their
  push direction, coloured by the rank of the strategy's utility among them (viridis: yellow = highest); the
  chosen pushes as arrows p_start -> p_end (paper Eq. 9; the box task's shifted by the contact offset); the pushed
  sphere (or box, turned) at its start (translucent) and rest position; the second sphere likewise; a caption.
- names.LP_MARKERS_TOPIC, with every logged LP snapshot: each region that holds inputs as a cube over its (x, y)
  cell, stacked by push angle (the region's alpha bin sets the height), coloured by its LP (viridis); the box
  task's 4-d regions are not drawn.
Every array of the per-iteration topics starts with DELETEALL, so nothing of an earlier iteration lingers.
"""
from __future__ import annotations

import functools

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point, Pose, Quaternion, Vector3
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from musel_ros.records import IterationRecord, LearningProgressRecord, SceneRecord

FRAME = "world"
CANDIDATE_LINE = 0.025        # [m] length of a candidate's direction line
LINE_WIDTH = 0.003            # [m]
ARROW = Vector3(x=0.006, y=0.014, z=0.018)  # shaft diameter, head diameter, head length [m]
LIFT = 0.002                  # [m] above the table, so flat markers are not hidden in it
LP_HEIGHT = 0.35              # [m] the LP lattice spans z = LP_BASE .. LP_BASE + LP_HEIGHT over the alpha range
LP_BASE = 0.12
CAPTION_HEIGHT = 0.03         # [m] text size
TABLE, WALL, REGION, KEEP_OUT = ((0.85, 0.85, 0.8, 1.0), (0.55, 0.45, 0.35, 1.0), (0.2, 0.6, 0.2, 1.0),
                                 (0.8, 0.2, 0.2, 0.6))
SPHERE, SECOND, PUSH = (0.9, 0.25, 0.1), (0.2, 0.4, 0.9), (0.95, 0.85, 0.2, 1.0)
START_ALPHA = 0.35


def stamp(ns: int) -> Time:
    return Time(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def color(rgba) -> ColorRGBA:
    r, g, b, a = (float(v) for v in rgba)
    return ColorRGBA(r=r, g=g, b=b, a=a)


@functools.cache
def _viridis():
    from matplotlib import colormaps

    return colormaps["viridis"]  # the registry hands out a copy per lookup: once per process


def viridis(values: np.ndarray) -> list[ColorRGBA]:
    """Colours for values in [0, 1]."""
    return [color(c) for c in _viridis()(np.clip(values, 0.0, 1.0))]


def ranks(values: np.ndarray) -> np.ndarray:
    """Each value's rank among values scaled to [0, 1] (utilities span decades: ranks colour them evenly)."""
    values = np.nan_to_num(np.asarray(values, dtype=float), nan=-np.inf)
    if len(values) < 2:
        return np.ones(len(values))
    return np.argsort(np.argsort(values, kind="stable"), kind="stable") / (len(values) - 1)


def point(x, y, z=LIFT) -> Point:
    return Point(x=float(x), y=float(y), z=float(z))


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(z=float(np.sin(yaw / 2)), w=float(np.cos(yaw / 2)))


def marker(header: Header, ns: str, kind: int, marker_id: int = 0, **fields) -> Marker:
    fields.setdefault("pose", Pose(orientation=Quaternion(w=1.0)))
    return Marker(header=header, ns=ns, id=marker_id, type=kind, action=Marker.ADD, **fields)


def delete_all(header: Header) -> Marker:
    return Marker(header=header, action=Marker.DELETEALL)


def scene_markers(scene: SceneRecord, header: Header) -> MarkerArray:
    markers = []
    for i, (name, centre, half, yaw) in enumerate(scene.boxes):
        markers.append(marker(header, "scene/" + ("table" if name == "table" else "walls"), Marker.CUBE, i,
                              pose=Pose(position=point(*centre), orientation=yaw_quaternion(yaw)),
                              scale=Vector3(x=2 * half[0], y=2 * half[1], z=2 * half[2]),
                              color=color(TABLE if name == "table" else WALL)))
    outline = [point(x, y) for x, y in scene.region_polygon]
    markers.append(marker(header, "scene/allowed_region", Marker.LINE_STRIP, points=outline + outline[:1],
                          scale=Vector3(x=LINE_WIDTH), color=color(REGION)))
    for i, (cx, cy, radius) in enumerate(scene.excluded_disks):
        markers.append(marker(header, "scene/keep_out", Marker.CYLINDER, i,
                              pose=Pose(position=point(cx, cy), orientation=Quaternion(w=1.0)),
                              scale=Vector3(x=2 * radius, y=2 * radius, z=0.001), color=color(KEEP_OUT)))
    return MarkerArray(markers=markers)


def iteration_markers(view: IterationRecord, scene: SceneRecord, header: Header) -> MarkerArray:
    r, z = scene.push_distance, scene.sphere_radius
    markers = [delete_all(header)]
    if len(view.candidates):
        alpha, x, y = view.candidates[:, :3].T
        ends = np.stack([x + CANDIDATE_LINE * np.cos(alpha), y + CANDIDATE_LINE * np.sin(alpha)], axis=1)
        points = [p for c, e in zip(view.candidates, ends) for p in (point(c[1], c[2]), point(*e))]
        colors = [c for c in viridis(ranks(view.candidate_utility)) for _ in range(2)]
        markers.append(marker(header, "candidates", Marker.LINE_LIST, points=points, colors=colors,
                              scale=Vector3(x=LINE_WIDTH), color=color((1, 1, 1, 1))))
    starts, alpha = view.inputs[:, 1:3], view.inputs[:, 0]
    direction = np.stack([np.cos(alpha), np.sin(alpha)], axis=1)
    offset = view.inputs[:, 3:4] if view.inputs.shape[1] > 3 else np.zeros((len(alpha), 1))  # the box task's
    lines = starts + offset * np.stack([-direction[:, 1], direction[:, 0]], axis=1)
    for i, (centre, d) in enumerate(zip(lines, direction)):
        markers.append(marker(header, "push", Marker.ARROW, i, points=[point(*(centre - r * d), z),
                                                                         point(*(centre + r * d), z)],
                              scale=ARROW, color=color(PUSH)))
    if scene.task == "box":
        effects = view.outcomes.effects
        for suffix, xy, yaw, opacity in (("start", starts, alpha, START_ALPHA),
                                         ("rest", starts + effects[:, :2], alpha + effects[:, 2] / z, 1.0)):
            for i, ((a, b), angle) in enumerate(zip(xy, yaw)):
                markers.append(marker(header, f"box/{suffix}", Marker.CUBE, i,
                                      pose=Pose(position=point(a, b, z), orientation=yaw_quaternion(angle)),
                                      scale=Vector3(x=2 * z, y=2 * z, z=2 * z), color=color((*SPHERE, opacity))))
        spheres = []
    else:
        spheres = [("sphere", SPHERE, starts, view.outcomes.effects)]
    if scene.second_sphere_xy is not None:
        home = np.tile(scene.second_sphere_xy, (len(starts), 1))
        second = np.column_stack([view.outcomes.extra("second_dx"), view.outcomes.extra("second_dy")])
        spheres.append(("second_sphere", SECOND, home, second))
    diameter = Vector3(x=2 * z, y=2 * z, z=2 * z)
    for ns, rgb, start, effect in spheres:
        for suffix, xy, opacity in (("start", start, START_ALPHA), ("rest", start + effect, 1.0)):
            markers.append(marker(header, f"{ns}/{suffix}", Marker.SPHERE_LIST, points=[point(a, b, z) for a, b in xy],
                                  scale=diameter, color=color((*rgb, opacity))))
    caption = f"iteration {view.iteration}: {view.strategy}, {len(view.inputs)} push(es)"
    centre = scene.boxes[0][1]
    markers.append(marker(header, "caption", Marker.TEXT_VIEW_FACING, text=caption, color=color((1, 1, 1, 1)),
                          pose=Pose(position=point(centre[0], centre[1], LP_BASE + LP_HEIGHT + 0.05),
                                    orientation=Quaternion(w=1.0)),
                          scale=Vector3(z=CAPTION_HEIGHT)))
    return MarkerArray(markers=markers)


def learning_progress_markers(snapshot: LearningProgressRecord, scene: SceneRecord, header: Header) -> MarkerArray:
    bins = np.asarray(snapshot.bins)
    if len(bins) != 3:  # the lattice is drawn over (alpha, x, y); the box task's has a fourth dimension
        return MarkerArray(markers=[delete_all(header)])
    # The LP regions split the input box: alpha's range x the region's bounding box (TaskSpace.lower/upper).
    lower = np.array([scene.alpha_range[0], *scene.region_polygon.min(axis=0)])
    upper = np.array([scene.alpha_range[1], *scene.region_polygon.max(axis=0)])
    size = (upper - lower) / bins
    held = np.flatnonzero(np.asarray(snapshot.history_length) > 0)
    index = np.stack(np.unravel_index(held, bins), axis=1)  # (alpha, x, y) bin of each region (C order)
    centre = lower + (index + 0.5) * size
    height = LP_HEIGHT / bins[0]
    z = LP_BASE + (index[:, 0] + 0.5) * height
    lp = np.asarray(snapshot.learning_progress)[held]
    markers = [delete_all(header)]
    if len(held):
        markers.append(marker(header, "learning_progress", Marker.CUBE_LIST,
                              points=[point(x, y, h) for (_, x, y), h in zip(centre, z)], colors=viridis(lp),
                              scale=Vector3(x=0.9 * size[1], y=0.9 * size[2], z=0.9 * height),
                              color=color((1, 1, 1, 1))))
    return MarkerArray(markers=markers)


def header_at(stamp_ns: int) -> Header:
    return Header(frame_id=FRAME, stamp=stamp(stamp_ns))
