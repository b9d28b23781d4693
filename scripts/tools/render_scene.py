#!/usr/bin/env python3
"""Render the push task to a PNG: the arm at p_start, walls, spheres, and a top view of the allowed region.

Usage: .venv/bin/python scripts/tools/render_scene.py [--task two_sphere] [--out results/scene.png]
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pybullet  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

from musel_ros.world.config import TASKS, WorldConfig
from musel_ros.world.push import PushWorld  # noqa: E402

IMAGE_SIZE = (960, 720)
REGION_RGBA = (0.2, 0.45, 1.0, 0.45)


def add_region_overlay(world: PushWorld):
    """A flat, visual-only polygon on the table showing the allowed initial positions (rendering only)."""
    poly = world.task_space.region.polygon
    z = 0.001
    vertices = [[x, y, z] for x, y in poly] + [[poly[:, 0].mean(), poly[:, 1].mean(), z]]
    centre = len(poly)
    indices = []
    for i in range(len(poly)):
        indices += [centre, i, (i + 1) % len(poly)]
    client = world.scene.client
    shape = pybullet.createVisualShape(pybullet.GEOM_MESH, vertices=vertices, indices=indices,
                                       rgbaColor=REGION_RGBA, physicsClientId=client)
    pybullet.createMultiBody(0, -1, shape, [0, 0, 0], physicsClientId=client)


def camera_image(world: PushWorld) -> np.ndarray:
    c = world.config
    target = [np.mean(c.arena_x), np.mean(c.arena_y), 0.0]
    view = pybullet.computeViewMatrixFromYawPitchRoll(target, 1.3, yaw=125, pitch=-42, roll=0, upAxisIndex=2)
    proj = pybullet.computeProjectionMatrixFOV(fov=50, aspect=IMAGE_SIZE[0] / IMAGE_SIZE[1], nearVal=0.05,
                                               farVal=5.0)
    _, _, rgba, _, _ = pybullet.getCameraImage(*IMAGE_SIZE, view, proj, renderer=pybullet.ER_TINY_RENDERER,
                                               physicsClientId=world.scene.client)
    return np.reshape(rgba, (IMAGE_SIZE[1], IMAGE_SIZE[0], 4))[..., :3]


def top_view(ax, world: PushWorld, push: tuple[float, ...]):
    c, space = world.config, world.task_space
    for centre, half, yaw in world.config.wall_boxes():
        corners = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * half
        rot = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
        ax.add_patch(Polygon(corners @ rot.T + centre, color="saddlebrown"))
    ax.add_patch(Polygon(space.region.polygon, color=REGION_RGBA[:3], alpha=0.35, label="allowed initial positions"))
    for cx, cy, radius in space.region.excluded_disks:
        ax.add_patch(Circle((cx, cy), radius, fill=False, ls="--", color="navy", label="keep-out of sphere 2"))
        ax.add_patch(Circle((cx, cy), c.sphere_radius, color="royalblue", label="sphere 2"))
    alpha, x, y = push[:3]
    start, end = world._push_line(*push)
    if c.has_box:
        h = c.box_half_size
        corners = np.array([[-h, -h], [h, -h], [h, h], [-h, h]])
        rot = np.array([[math.cos(alpha), -math.sin(alpha)], [math.sin(alpha), math.cos(alpha)]])
        ax.add_patch(Polygon(corners @ rot.T + (x, y), color=(0.9, 0.25, 0.1), label="pushed box"))
    else:
        ax.add_patch(Circle((x, y), c.sphere_radius, color=(0.9, 0.25, 0.1), label="pushed sphere"))
    ax.annotate("", xy=end, xytext=start, arrowprops=dict(arrowstyle="->", color="k", lw=1.5))
    ax.plot(*start, "ko", ms=3, label=r"$p_{start} \to p_{end}$")
    reach = np.linspace(-0.6, 0.6, 100)
    for radius in (0.36, 0.80):
        ax.plot(radius * np.cos(reach), radius * np.sin(reach), ":", color="gray", lw=1)
    ax.set_xlim(c.arena_x[0] - 0.06, c.arena_x[1] + 0.06)
    ax.set_ylim(c.arena_y[0] - 0.06, c.arena_y[1] + 0.06)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (away from the arm's base)")
    ax.set_ylabel("y [m]")
    ax.set_title("top view (dotted: the arm's reach with the tool down)")
    ax.legend(loc="lower left", fontsize=7)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", choices=TASKS, default="one_sphere")
    parser.add_argument("--alpha", type=float, default=0.5, help="push angle of the staged push [rad]")
    parser.add_argument("--offset", type=float, default=0.012, help="box task: contact offset of the push [m]")
    parser.add_argument("--out", type=Path, default=Path("results/scene.png"))
    args = parser.parse_args(argv)
    with PushWorld(WorldConfig(task=args.task)) as world:
        # Stage the allowed position nearest the region's centroid (the centroid may be in a keep-out disk).
        positions = world.task_space.sample(500, np.random.default_rng(0))[:, 1:3]
        centre = world.task_space.region.polygon.mean(axis=0)
        push = (args.alpha, *positions[np.argmin(np.linalg.norm(positions - centre, axis=1))])
        push += (args.offset,) if world.config.has_box else ()
        world.task_space.validate(push)
        world.stage(*push)
        add_region_overlay(world)
        fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.2), gridspec_kw={"width_ratios": [1.35, 1]})
        left.imshow(camera_image(world))
        left.set_axis_off()
        left.set_title(f"{args.task}: KUKA iiwa at p_start, alpha = {args.alpha:.2f} rad"
                       + (f", contact offset {1e3 * args.offset:.0f} mm" if world.config.has_box else ""))
        top_view(right, world, push)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
