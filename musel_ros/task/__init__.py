"""The task vocabulary: what any effect-prediction task is, whoever executes it (the push world, a task of your
own, a robot behind the graph's task node).

  space      a task's input and effect spaces (TaskSpace and its dimensions), the Task interface, input checks
  units      the units an RMSE is said in (a task's effect unit, or normalised for mixed units)
  test_grid  the test grid of any task: its cache and its execution in chunks through the task

This package is the face a task of your own imports (docs/PLUG_IN.md): `from musel_ros.task import TaskSpace,
InputDimension, EffectDimension, LINEAR`. Which task a run names, and what it opens, is the run's business
(musel_ros.run.task_refs, musel_ros.run.task_kinds); the push tasks are the world's (musel_ros.world).
"""
from musel_ros.task.space import (ANGLE, LINEAR, EffectDimension, InputDimension, InvalidInputError, Region, Task,
                                  TaskSpace)

__all__ = ["ANGLE", "LINEAR", "EffectDimension", "InputDimension", "InvalidInputError", "Region", "Task", "TaskSpace"]
