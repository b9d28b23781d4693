"""The Foxglove-ready run log: viewer markers in every run's MCAP, decoded by an independent reader (rosbags), drawn
where the experiences say, small enough per iteration, and the committed Foxglove layout names what the log holds."""
import json
import math

import numpy as np
import pytest
from rosbags.highlevel import AnyReader

from conftest import REPO
from runutil import musel_run_here
from musel_ros import names
from musel_ros.records import ExecutionRecord, IterationRecord
from musel_ros.ros.markers import header_at, iteration_markers
from musel_ros.world.config import WorldConfig

N_ITER, K, M_CAND, SHOWN = 12, 2, 40, 25
VIRIDIS_TOP, VIRIDIS_BOTTOM = (0.993248, 0.906157, 0.143936), (0.267004, 0.004874, 0.329415)  # matplotlib's table
MARKER_BYTES_LIMIT = 50 * 1024
SECOND_SPHERE = ("second_dx", "second_dy")


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    runs = tmp_path_factory.mktemp("runs")
    result = musel_run_here(
        "--in-process", "--task", "two_sphere", "--n-iter", N_ITER, "--k", K, "--m-cand", M_CAND,
        "--marker-candidates", SHOWN, "--eval-every", "6", "--grid", "2", "3", "3", "--lp-log-every", "4",
        "--runs-dir", runs, "--run-id", "viz", "--no-progress")
    assert result.returncode == 0, result.stderr
    messages = {}
    with AnyReader([runs / "viz" / "experiences.mcap"]) as reader:
        for connection, timestamp, raw in reader.messages():
            messages.setdefault(connection.topic, []).append(
                (timestamp, len(raw), reader.deserialize(raw, connection.msgtype)))
    return messages


def by_ns(array, ns):
    return [m for m in array.markers if m.ns == ns]


def xy(points):
    return np.array([[p.x, p.y] for p in points])


def test_every_iteration_has_its_markers_in_frame_world_stamped_with_the_log_time(run):
    iterations = run[names.MARKERS_TOPIC]
    assert len(iterations) == N_ITER + 1  # iteration 0 (the random start) and every iteration
    for timestamp, _, array in iterations + run[names.SCENE_TOPIC] + run[names.LP_MARKERS_TOPIC]:
        assert array.markers[0].action in (0, 3)
        for marker in array.markers:
            assert marker.header.frame_id == "world"
            assert marker.header.stamp.sec * 10**9 + marker.header.stamp.nanosec == timestamp
    assert [m.action for m in iterations[1][2].markers][0] == 3, "each iteration starts by clearing the last"


def test_pushes_and_spheres_are_drawn_where_the_experiences_are(run):
    """Arrows from p_start to p_end of Eq. 9 and the sphere's start and rest (start + logged effect)."""
    r = WorldConfig(task="two_sphere").push_distance
    experiences = [m for _, _, m in run[names.EXPERIENCE_TOPIC]]
    offset = 0
    for _, _, array in run[names.MARKERS_TOPIC]:
        arrows = by_ns(array, "push")
        rows = experiences[offset:offset + len(arrows)]
        offset += len(arrows)
        assert len(arrows) == (1 if rows[0].iteration == 0 else K)
        assert {e.iteration for e in rows} == {rows[0].iteration}
        for arrow, e in zip(arrows, rows):
            alpha, x, y = e.input_raw
            start, end = xy(arrow.points)
            assert np.allclose(start, [x - r * math.cos(alpha), y - r * math.sin(alpha)], atol=1e-12)
            assert np.allclose(end, [x + r * math.cos(alpha), y + r * math.sin(alpha)], atol=1e-12)
        (start,), (rest,) = by_ns(array, "sphere/start"), by_ns(array, "sphere/rest")
        assert np.allclose(xy(start.points), [e.input_raw[1:] for e in rows], atol=1e-12)
        assert np.allclose(xy(rest.points), [e.input_raw[1:] + e.effect for e in rows], atol=1e-12)
        (second,) = by_ns(array, "second_sphere/start")
        assert np.allclose(xy(second.points), WorldConfig(task="two_sphere").second_sphere_xy)
    assert offset == len(experiences) == 1 + N_ITER * K


def test_candidates_lie_in_the_allowed_region_and_point_along_their_push(run):
    space = WorldConfig(task="two_sphere").task_space()
    for _, _, array in run[names.MARKERS_TOPIC][1:]:
        (lines,) = by_ns(array, "candidates")
        ends = xy(lines.points)
        starts, tips = ends[0::2], ends[1::2]
        assert len(starts) == SHOWN and len(lines.colors) == 2 * SHOWN
        alpha = np.arctan2(*(tips - starts).T[::-1])
        space.validate(np.column_stack([alpha, starts]))  # raises for a position outside the region


def test_the_highest_utility_is_drawn_yellow_and_the_lowest_purple():
    record = IterationRecord(3, "musel", np.array([[0.1, 0.5, 0.0], [-0.2, 0.6, 0.1], [0.3, 0.55, -0.1]]),
                             np.array([2e-3, 5e-7, 4e-5]), np.array([[0.0, 0.5, 0.05]]),
                             ExecutionRecord(np.array([[0.01, 0.0]]), np.array([True])))
    array = iteration_markers(record, WorldConfig().scene_record(), header_at(0))
    (lines,) = by_ns(array, "candidates")
    colours = [(c.r, c.g, c.b) for c in lines.colors[0::2]]
    assert np.allclose(colours[0], VIRIDIS_TOP, atol=1e-3)
    assert np.allclose(colours[1], VIRIDIS_BOTTOM, atol=1e-3)
    assert not by_ns(array, "second_sphere/start"), "one sphere: no second sphere"


def test_the_scene_has_the_table_five_walls_and_the_allowed_region(run):
    ((_, _, scene),) = run[names.SCENE_TOPIC]
    assert len(by_ns(scene, "scene/table")) == 1 and len(by_ns(scene, "scene/walls")) == 5
    (outline,) = by_ns(scene, "scene/allowed_region")
    polygon = WorldConfig(task="two_sphere").task_space().region.polygon
    assert np.allclose(xy(outline.points), np.vstack([polygon, polygon[:1]]))
    (disk,) = by_ns(scene, "scene/keep_out")
    assert math.isclose(disk.pose.position.x, 0.66) and math.isclose(disk.pose.position.y, -0.06)


def test_lp_regions_are_drawn_at_each_logged_snapshot(run):
    snapshots, cubes = run[names.LEARNING_PROGRESS_TOPIC], run[names.LP_MARKERS_TOPIC]
    assert len(snapshots) == len(cubes) == N_ITER // 4
    for (_, _, snapshot), (_, _, array) in zip(snapshots, cubes):
        (lattice,) = by_ns(array, "learning_progress")
        held = np.asarray(snapshot.history_length) > 0
        assert len(lattice.points) == held.sum() == len(lattice.colors)


def test_marker_messages_stay_small(run):
    """Under 50 KiB per iteration, even drawing all of the paper's m_cand = 500 candidates (about 80 bytes each)."""
    from rclpy.serialization import serialize_message

    assert max(size for _, size, _ in run[names.MARKERS_TOPIC]) <= MARKER_BYTES_LIMIT
    config = WorldConfig(task="two_sphere")
    candidates = config.task_space().sample(500, np.random.default_rng(0))
    record = IterationRecord(1, "musel", candidates, np.arange(500.0), candidates[:1],
                             ExecutionRecord(np.zeros((1, 2)), np.array([True]), SECOND_SPHERE, np.zeros((1, 2))))
    assert len(serialize_message(iteration_markers(record, config.scene_record(), header_at(0)))) <= MARKER_BYTES_LIMIT


def test_the_foxglove_layout_names_topics_and_fields_the_log_has(run):
    layout = json.loads((REPO / "docs" / "foxglove" / "musel_layout.json").read_text())
    panels = layout["configById"]
    three_d = next(v for k, v in panels.items() if k.startswith("3D!"))
    assert set(three_d["topics"]) == {names.SCENE_TOPIC, names.MARKERS_TOPIC, names.LP_MARKERS_TOPIC}
    assert three_d["followTf"] == "world"
    plot = next(v for k, v in panels.items() if k.startswith("Plot!"))
    table = next(v for k, v in panels.items() if k.startswith("Table!"))
    paths = [p["value"] for p in plot["paths"]] + [plot["xAxisPath"]["value"], table["topicPath"]]
    for path in paths:
        topic, _, field = path.partition(".")
        assert topic in run, f"{topic} is not in the run's log"
        if field:
            assert hasattr(run[topic][0][2], field), f"{topic} has no field {field}"
    referenced = set(json.dumps(layout["layout"]).replace('"', " ").split())
    assert set(panels) <= referenced, "every configured panel is placed in the layout"
