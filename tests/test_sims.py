"""k pushes across N sim nodes: the same experiences as one sim, and nothing lost when one of them dies mid-run."""
import subprocess
import threading

import numpy as np
import pytest
from rclpy.executors import MultiThreadedExecutor

from conftest import REPO, VENV_BIN, graph_domain
from logutil import kill_when
from runutil import musel_run_here
from musel_ros import names
from musel_ros.ros.params_file import renamed_sections
from musel_ros.run.config import RunConfig
from musel_ros.run.folder import RunFolder
from musel_ros.run.in_process import InProcessBackend
from musel_ros.run.task_kinds import open_task
from musel_ros.run.loop import run_loop
from musel_ros.run.measures import Measures
from musel_ros.world import test_grid as test_grids

COLUMNS = ("iteration", "alpha", "pos_x", "pos_y", "effect_dx", "effect_dy", "sigma", "utility")


def dataset(rows):
    return np.array([[row[c] for c in COLUMNS] for row in rows], dtype=float)


def test_sim_names_and_their_services():
    assert [names.sim_node(i) for i in range(3)] == ["sim", "sim_1", "sim_2"]
    assert names.services_of_node("sim_2") == ("/musel/sim_2/describe_task", "/musel/sim_2/execute")
    assert names.services_of_node("sim") == names.SERVICES_OF_NODE["sim"]
    for wrong in ("sim_0", "sim_x", "simulator", "planner"):
        with pytest.raises(ValueError, match="no graph node"):
            names.services_of_node(wrong)


def test_an_extra_sim_gets_the_sim_section_of_a_parameters_file():
    document = {"/musel/sim": {"ros__parameters": {"task": "two_sphere"}},
                "/musel/learner": {"ros__parameters": {"n_inducing": 20}},
                "/**": {"ros__parameters": {"use_sim_time": False}}}
    assert renamed_sections(document, "/musel/sim", "/musel/sim_1") == {
        "/**": {"ros__parameters": {"use_sim_time": False}},
        "/musel/sim_1": {"ros__parameters": {"task": "two_sphere"}}}


class Sink(list):
    def __call__(self, record):
        self.append(record)


CONFIG = RunConfig(task="two_sphere", n_iter=6, k=2, eval_every=6, grid=(2, 3, 3), seed=4)


class DriverCrash(Exception):
    """An exception type no handler of any node knows."""


class Broken:
    """A task whose execute raises what no handler expects: its node answers "internal error: ..."."""

    def __init__(self, task):
        self.task_space = task.task_space

    def execute(self, raw):
        raise DriverCrash("the robot's driver crashed")


def on_two_sims(context, break_second: bool = False):
    """CONFIG on a graph of two sims, learner, selector and orchestrator in one process: (records, pushes served
    by each sim)."""
    import rclpy

    from learner_node.node import LearnerNode
    from musel_ros.ros.graph_backend import GraphBackend
    from selector_node.node import SelectorNode
    from sim_node.node import SimNode

    grid = test_grids.load_or_create(CONFIG.world_config(), CONFIG.grid, workers=1, progress=False)
    world = {"task": "two_sphere"}
    sims = [SimNode(world, context=context), SimNode(world, node_name="sim_1", context=context)]
    if break_second:
        sims[1].task_server.task = Broken(sims[1].world)
    nodes = [*sims, LearnerNode(context=context), SelectorNode(context=context),
             rclpy.create_node("orchestrator", namespace="musel", context=context)]
    executor = MultiThreadedExecutor(context=context)
    for node in nodes:
        executor.add_node(node)
    records = Sink()
    try:
        backend = GraphBackend(nodes[-1], executor, sims=2)
        assert backend.configuration()["sim_nodes"] == ["/musel/sim", "/musel/sim_1"]
        backend.acquire("test-sims", "tests/test_sims.py")
        run_loop(backend, CONFIG, Measures.of(CONFIG, backend.task_space, grid), records, progress=False)
    finally:
        executor.shutdown()
        served = [s.pushes_served for s in sims]
        for node in nodes:
            node.destroy_node()
    return records, served


@pytest.fixture(scope="module")
def alone_records():
    """CONFIG in-process: one world, as one sim."""
    grid = test_grids.load_or_create(CONFIG.world_config(), CONFIG.grid, workers=1, progress=False)
    records = Sink()
    alone = InProcessBackend(open_task(CONFIG.task_ref()), CONFIG.model_config(), CONFIG.selector_config(),
                             sink=records)
    try:
        run_loop(alone, CONFIG, Measures.of(CONFIG, alone.task_space, grid), records, progress=False)
    finally:
        alone.close()
    return records


def experiences(records):
    return np.array([[r.iteration, *r.input_raw, *r.effect, r.sigma, r.utility] for r in records
                     if type(r).__name__ == "ExperienceRecord"])


def second_sphere(records):
    return np.concatenate([r.outcomes.extras for r in records if type(r).__name__ == "IterationRecord"])


def test_two_sims_in_one_process_push_what_one_world_pushes(ros_context, alone_records):
    """N=2, k=2 on the graph gives bitwise the experiences of the in-process run (one world, as N=1), and each sim
    served half of the pushes."""
    records, served = on_two_sims(ros_context)
    assert served == [1 + CONFIG.n_iter, CONFIG.n_iter]  # m_init = 1 went to the first
    assert len(experiences(records)) == 1 + CONFIG.n_iter * CONFIG.k
    assert np.array_equal(experiences(records), experiences(alone_records), equal_nan=True)
    assert np.array_equal(second_sphere(records), second_sphere(alone_records))


def test_a_sim_that_answers_with_an_internal_error_leaves_the_rotation_and_nothing_is_lost(ros_context,
                                                                                            alone_records):
    records, served = on_two_sims(ros_context, break_second=True)
    assert served == [1 + CONFIG.n_iter * CONFIG.k, 0], "the first sim pushed everything"
    assert np.array_equal(experiences(records), experiences(alone_records), equal_nan=True)


def test_a_sim_killed_mid_run_has_its_pushes_redone_on_the_other(tmp_path):
    """start_nodes.sh --sims 2 (no supervision): SIGKILL sim_1 mid-run; the run ends on the remaining sim with every
    experience once, equal to the in-process run of the same seed."""
    n_iter, k = 30, 2
    run = ["--n-iter", str(n_iter), "--k", str(k), "--grid", "2", "3", "3", "--eval-every", "20", "--seed", "6",
           "--no-progress"]
    logs, runs = tmp_path / "nodes", tmp_path / "runs"
    domain = graph_domain()
    process = subprocess.Popen(
        ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--sims", "2", "--log-dir",
         str(logs), "--", str(VENV_BIN / "musel-run"), "--sims", "2", *run, "--runs-dir", str(runs), "--run-id",
         "two-sims", "--call-timeout", "5"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    killed = []
    injector = threading.Thread(target=kill_when, args=(runs / "two-sims" / "experiences.mcap", 25,
                                                        logs / "sim_node_1.pid", killed))
    injector.start()
    out, err = process.communicate(timeout=600)
    injector.join()
    assert process.returncode == 0, err
    assert killed == [25], "the sim was killed while the run was going"
    assert "/musel/sim_1 failed mid-batch" in err, err

    reference = musel_run_here("--in-process", *run, "--runs-dir", runs, "--run-id", "reference")
    assert reference.returncode == 0, reference.stderr
    got = dataset(RunFolder(runs / "two-sims").experiences())
    assert got.shape[0] == 1 + n_iter * k, "no experience lost or duplicated"
    assert np.array_equal(got, dataset(RunFolder(runs / "reference").experiences()), equal_nan=True)
