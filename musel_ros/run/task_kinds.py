"""The one place that knows the kinds of task a run names (musel_ros.run.task_refs): what each opens for a run to execute,
and the source of its test grid (musel_ros.task.test_grid). A push task opens a pybullet world and simulates its grid in
worker processes (musel_ros.world); a task of your own is the loaded object, its grid executed through it."""
from __future__ import annotations

from musel_ros.task import Task
from musel_ros.run.task_refs import PushTaskRef, own_task
from musel_ros.task.test_grid import GridSource, TaskGrid


def open_task(task_ref, own: bool = False, world_process: bool = False) -> Task:
    """The task a run executes: a push world (always its own), or the loaded task of your own; own: an instance for
    this run alone (musel_ros.run.task_refs.own_task: the runs of a lockstep group share a process); world_process:
    a push world in a process of its own (musel_ros.world.process: the same effects, its pushes beside this process's
    work; a task of your own executes in this process either way)."""
    if isinstance(task_ref, PushTaskRef):
        if world_process:
            from musel_ros.world.process import WorldProcess

            return WorldProcess(task_ref.world)
        from musel_ros.world.push import PushWorld

        return PushWorld(task_ref.world)
    return own_task(task_ref.spec) if own else task_ref.task


def grid_source(task_ref) -> GridSource:
    """How the run's test grid is executed: a push world's pushes simulated in parallel, else through the task."""
    if isinstance(task_ref, PushTaskRef):
        from musel_ros.world.test_grid import PushGrid

        return PushGrid(task_ref.world)
    return TaskGrid(task_ref.task)
