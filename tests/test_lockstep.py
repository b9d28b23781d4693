"""Lockstep groups (musel_ros.run.lockstep, `musel-run --group`): runs in one process, their models trained as one
batched computation, give bitwise the runs they give alone, stay resumable alone, and fail alone."""
import signal
import subprocess
import threading
import time

import numpy as np
import pytest
import yaml

from conftest import VENV_BIN
from runutil import musel_run, musel_run_here
from musel_ros.run import load_run
from musel_ros.run.folder import RunFolder
from musel_ros.run.group_timing import read_timing
from musel_ros.run.lockstep import Rendezvous, Turns

N_ITER, EVAL_EVERY = 30, 10
COMMON = {"n_iter": N_ITER, "eval_every": EVAL_EVERY, "grid": [2, 3, 3]}
MEMBERS = [("musel-s0", {"strategy": "musel", "seed": 0}),
           ("ivr-s1", {"strategy": "ivr", "seed": 1}),  # its model answers a joint covariance from a thread
           ("random-s2", {"strategy": "random", "seed": 2, "settings": ["sigma_source=latent"]})]
TIMES = {"train_time", "select_time", "push_time"}


def solo_args(run: dict) -> list[str]:
    args = ["--in-process", "--no-progress"]
    for key, value in run.items():
        flag = "--" + key.replace("_", "-")
        args += [flag, *map(str, value)] if isinstance(value, list) else [flag, str(value)]
    return args


def write_spec(path, members, common=COMMON):
    path.write_text(yaml.safe_dump({"runs": [{"run_id": name, "run": {**common, **run}} for name, run in members]}))
    return path


def recorded(run_dir):
    """Every experience field but the wall times, and every evaluation, of a run folder, as text (exact for
    floats, and NaN equals NaN)."""
    folder = RunFolder(run_dir)
    experiences = [repr({k: v for k, v in e.items() if k not in TIMES}) for e in folder.experiences()]
    evaluations = [repr((e.iteration, e.rmse, e.nll, e.sigma_error_spearman)) for e in folder.evaluations()]
    return experiences, evaluations


@pytest.fixture(scope="module")
def alone(tmp_path_factory):
    runs = tmp_path_factory.mktemp("alone")
    for name, run in MEMBERS:
        result = musel_run_here(*solo_args({**COMMON, **run}), "--runs-dir", runs, "--run-id", name)
        assert result.returncode == 0, result.stderr
    return runs


@pytest.mark.parametrize("world_processes", [True, False])
def test_a_group_gives_bitwise_the_runs_each_gives_alone(alone, tmp_path, world_processes):
    """Its push worlds in processes of their own (the default, musel_ros.world.process) or in the group's."""
    result = musel_run("--group", str(write_spec(tmp_path / "spec.yaml", MEMBERS)), "--runs-dir", str(tmp_path),
                       "--timing", str(tmp_path / "timing.csv"), *([] if world_processes else ["--no-world-processes"]))
    assert result.returncode == 0, result.stderr
    # Its timing rows (musel_ros.run.group_timing): at round 0 (after the m_init pushes) and at the end.
    first, last = read_timing(tmp_path / "timing.csv")
    assert (first["rounds"], first["samples"], first["members"]) == (0, 1, 3)
    assert (last["rounds"], last["samples"], last["members"]) == (N_ITER, N_ITER + 1, 0)
    assert 0 < last["batched_cpu_s"] < last["cpu_s"] and last["wall_s"] > first["wall_s"]
    # The pushes' CPU is the world processes' (3 runs x N_ITER + 1 pushes of ~20 ms), or none outside the group's.
    assert (last["worlds_cpu_s"] > 3 * (N_ITER + 1) * 0.005) if world_processes else last["worlds_cpu_s"] == 0
    for name, _ in MEMBERS:
        experiences, evaluations = recorded(tmp_path / name)
        assert len(experiences) == N_ITER + 1 and len(evaluations) == 3
        assert (experiences, evaluations) == recorded(alone / name), name
        config = RunFolder(tmp_path / name).config()
        assert config["lockstep_group"] == {"size": 3, "runs": [n for n, _ in MEMBERS],
                                            "world_processes": world_processes}
        assert RunFolder(tmp_path / name).summary()["completed"]
        # The model each member keeps is its own row of the group's, and predicts as the run's alone does.
        query = np.random.default_rng(7).uniform([-1.0, 0.5, -0.1], [1.0, 0.7, 0.1], size=(20, 3))
        in_group, by_itself = (load_run(where / name).predict(query) for where in (tmp_path, alone))
        np.testing.assert_array_equal(in_group.mean, by_itself.mean)
        np.testing.assert_array_equal(in_group.std, by_itself.std)


def test_a_stopped_group_leaves_runs_that_resume_alone_to_the_uninterrupted_runs(alone, tmp_path):
    """Ctrl-C after the first evaluation of a group of two: each run's log up to the stop is bitwise that of the run
    done alone, and each resumes alone to bitwise the run done alone (its pushes after the resume come from a fresh
    world, which keeps no memory of earlier pushes: docs/SIMULATION.md, "Determinism")."""
    members = MEMBERS[:2]
    spec = write_spec(tmp_path / "spec.yaml", members)
    proc = subprocess.Popen([str(VENV_BIN / "musel-run"), "--group", str(spec), "--runs-dir", str(tmp_path / "group")],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    metrics = [tmp_path / "group" / name / "metrics.csv" for name, _ in members]
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not all(m.exists() and len(m.read_text().splitlines()) > 1 for m in metrics):
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    assert proc.wait(timeout=60) == 130, proc.stdout.read()
    for name, _ in members:
        stopped = tmp_path / "group" / name
        assert not RunFolder(stopped).summary()["completed"]
        assert len(RunFolder(stopped).config()["lockstep_group"]["runs"]) == 2
        before, _ = recorded(stopped)
        uninterrupted, _ = recorded(alone / name)
        assert EVAL_EVERY < len(before) < len(uninterrupted) and before == uninterrupted[:len(before)], name
        result = musel_run_here("--resume", stopped, "--no-progress")
        assert result.returncode == 0, result.stderr
        resumed, evaluations = recorded(stopped)
        assert resumed == uninterrupted and len(evaluations) == 3
        assert RunFolder(stopped).summary()["completed"]


def test_a_group_of_runs_out_of_step_is_refused_with_one_line(tmp_path):
    spec = write_spec(tmp_path / "spec.yaml", [("a", {"seed": 0}), ("b", {"seed": 1, "eval_every": EVAL_EVERY // 2})])
    result = musel_run("--group", str(spec), "--runs-dir", str(tmp_path))
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2 and len(lines) == 1 and "must share" in lines[0]
    assert not (tmp_path / "a").exists()


# ----------------------------------------------------------------------------------------------------- Rendezvous
def _members(rendezvous, work):
    """Run work(member) in one thread per member; {member: result or exception}."""
    outcomes = {}

    def member(index):
        try:
            outcomes[index] = work(index)
        except BaseException as exc:  # noqa: BLE001
            outcomes[index] = exc
        finally:
            rendezvous.leave(index)

    threads = [threading.Thread(target=member, args=(i,)) for i in range(3)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(10)
        assert not thread.is_alive()
    return outcomes


def test_the_rendezvous_computes_once_for_all_and_goes_on_without_a_member_that_left():
    rendezvous, batches = Rendezvous(3), []

    def compute(posted):
        batches.append(sorted(posted))
        return {m: 10 * p for m, p in posted.items()}

    def work(member):
        if member == 2:
            raise ValueError("this run failed before its first call")
        return [rendezvous.call(member, "double", step + member, compute) for step in range(3)]

    outcomes = _members(rendezvous, work)
    assert outcomes[0] == [0, 10, 20] and outcomes[1] == [10, 20, 30]
    assert isinstance(outcomes[2], ValueError)
    assert batches == [[0, 1]] * 3


def test_a_failed_computation_reaches_every_member_and_stop_interrupts_waiting_ones():
    rendezvous = Rendezvous(3)

    def failing(posted):
        raise np.linalg.LinAlgError("boom")

    outcomes = _members(rendezvous, lambda m: rendezvous.call(m, "train", None, failing))
    assert all(isinstance(o, RuntimeError) and "boom" in str(o) for o in outcomes.values())

    rendezvous = Rendezvous(3)
    threading.Timer(0.3, rendezvous.stop).start()
    outcomes = _members(rendezvous, lambda m: rendezvous.call(m, "train", None, dict) if m else time.sleep(1))
    assert isinstance(outcomes[1], KeyboardInterrupt) and isinstance(outcomes[2], KeyboardInterrupt)


def test_members_take_turns_and_give_them_up_while_they_wait():
    turns, order, entered = Turns(), [], threading.Event()
    turns.take()  # this thread is a member at work

    def other_member():
        turns.take()
        order.append("the other runs")
        entered.set()
        turns.give()
    thread = threading.Thread(target=other_member)
    thread.start()
    assert not entered.wait(0.3)  # it waits while this member holds its turn
    with turns.given_up():        # this member waits (at the rendezvous, for its push): the other gets the turn
        assert entered.wait(10)
    order.append("this one is back")
    turns.give()
    thread.join()
    assert order == ["the other runs", "this one is back"]
