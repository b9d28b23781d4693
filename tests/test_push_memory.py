"""A push world without memory: a push's effect depends only on its input, never on what the world pushed before.

Bullet solved each simulation island alone, stopping once that island's residual was small, and it takes islands
from broadphase pairs that it drops lazily, a history-dependent number of steps after two bodies part; so a sphere
could iterate with the arm's island or alone depending on earlier pushes. One constraint solve per step
(scene.ONE_SOLVE_PER_STEP) removed that (docs/SIMULATION.md, Determinism). Each test failed before it.
"""
import json
import sys

import numpy as np
import pytest

from conftest import REPO
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld

sys.path.insert(0, str(REPO / "scripts" / "checks"))
from fingerprint import EXPECTED, ORDERED_PUSHES, digest, ordered_inputs, platform_tag, pushed  # noqa: E402

ORDER_SEED = 2
CHAOTIC = (-0.0535, 0.7075, -0.0723)  # one_sphere input where a last-bit difference grows to tenths of a mm
N_EARLIER = 30            # pushes before the chaotic one (before the fix it differed after 27 of them)
EARLIER_SEED = 0
# Inputs of the other tasks that differed after 9 of their first 10 earlier pushes before the fix (by up to 4.5e-9 m
# and 2.1e-5 m), found by pushing random inputs after random others.
OTHER_TASKS_CHAOTIC = {"two_sphere": (0.0181, 0.5216, -0.1100), "box": (0.4386, 0.6227, 0.0903, -0.0092)}
N_EARLIER_OTHER_TASKS = 10


def differing_rows(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.flatnonzero([x.tobytes() != y.tobytes() for x, y in zip(a, b)])


def committed_in_order_digest() -> str | None:
    """The hash of the in-order pushes' effects in tests/fingerprint.json (scripts/checks/fingerprint.py --write), if it
    was made on this platform."""
    committed = json.loads(EXPECTED.read_text())
    return committed.get("ordered_pushes") if committed["platform"] == platform_tag() else None


def test_2000_random_pushes_in_two_orders_give_bitwise_the_same_effects():
    """The pushes in a random order, in a world of their own, against the same pushes in their own order: as
    committed (hashed when the fingerprint was written), or made here and now on a platform without one (and on a
    mismatch, to say which pushes differ)."""
    inputs = ordered_inputs()
    order = np.random.default_rng(ORDER_SEED).permutation(ORDERED_PUSHES)
    permuted = pushed(inputs[order])
    restored = np.empty_like(permuted)
    restored[order] = permuted
    committed = committed_in_order_digest()
    if committed is not None and digest(restored) == committed:
        return
    in_order = pushed(inputs)
    differ = differing_rows(in_order[order], permuted)
    assert len(differ) == 0, \
        f"{len(differ)} of {ORDERED_PUSHES} effects depend on the order, e.g. at {inputs[order][differ[:3]].tolist()}"
    assert committed is None or digest(in_order) == committed, \
        "the pushes agree in both orders but not with the committed ones: physics changed (bump SIM_VERSION and " \
        "run scripts/checks/fingerprint.py --write)"


def effects_fresh_and_after_each_earlier_push(config: WorldConfig, row, earlier: np.ndarray):
    """(the effect of row in a fresh world, its effects in that world after each of the earlier pushes)."""
    with PushWorld(config) as world:
        fresh = world.execute(np.array([row])).effects[0]
        after = []
        for other in earlier:
            world.execute(other[None])
            after.append(world.execute(np.array([row])).effects[0])
    return fresh, np.array(after)


def test_a_chaotic_push_gives_the_same_effect_fresh_and_after_each_of_30_other_pushes():
    config = WorldConfig()
    earlier = config.task_space().sample(N_EARLIER, np.random.default_rng(EARLIER_SEED))
    fresh, after = effects_fresh_and_after_each_earlier_push(config, CHAOTIC, earlier)
    differ = differing_rows(after, [fresh] * len(after))
    assert len(differ) == 0, f"after {len(differ)} of {N_EARLIER} earlier pushes: {after[differ[:1]]} != {fresh}"


@pytest.mark.parametrize("task", OTHER_TASKS_CHAOTIC)
def test_the_other_tasks_give_the_same_effect_fresh_and_after_each_of_10_other_pushes(task):
    config = WorldConfig(task=task)
    earlier = config.task_space().sample(N_EARLIER_OTHER_TASKS, np.random.default_rng(EARLIER_SEED))
    fresh, after = effects_fresh_and_after_each_earlier_push(config, OTHER_TASKS_CHAOTIC[task], earlier)
    differ = differing_rows(after, [fresh] * len(after))
    assert len(differ) == 0, \
        f"after {len(differ)} of {N_EARLIER_OTHER_TASKS} earlier pushes: {after[differ[:1]]} != {fresh}"
