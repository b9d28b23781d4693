"""Which task a run names: a push task of the paper (one_sphere, two_sphere, and the box: the pybullet world of
musel_ros.world), a task of your own, named `path/to/file.py:NAME` or `package.module:NAME`, where NAME is an
object with the musel_ros.task.Task interface (or a callable that returns one): examples/planar_arm.py, or
`served`: whatever the graph's task node serves (a robot whose driver is not Python), known only from its
TaskDescription, its test grid executed through the graph.

A TaskRef answers what a run needs to know before it runs, without loading a simulator: the task's space and
configuration hash, the scene viewers draw (push worlds only) and what the run record says. What a ref opens, the
task a run executes and the source of its test grid, is said in one place, musel_ros.run.task_kinds (the one that
may load the simulator).
"""
from __future__ import annotations

import hashlib
import importlib
import importlib.util
import sys
from pathlib import Path

from musel_ros.records import SceneRecord
from musel_ros.settings import to_dict
from musel_ros.task import Task, TaskSpace
from musel_ros.world.config import TASKS, WorldConfig

SPEC_SEPARATOR = ":"
SERVED = "served"  # the task the graph's task node describes (graph runs only)


def is_spec(name: str) -> bool:
    """A task of your own (path/to/file.py:NAME or package.module:NAME) rather than a push task's name."""
    return SPEC_SEPARATOR in name


_LOADED: dict[str, Task] = {}  # spec -> its task: one object per process, however often a run asks for it


def load_task(spec: str) -> Task:
    """The Task that `spec` names (a class or factory is called once; the same object for every later call);
    ValueError saying what is wrong in one line (no such file or module, an error in it, no such name, not a
    Task)."""
    if spec not in _LOADED:
        _LOADED[spec] = _load(spec)
    return _LOADED[spec]


def own_task(spec: str) -> Task:
    """A Task of `spec` for one run alone: its module executed anew (so a module-level task is a new object with
    state of its own), unless the loaded task says it may be shared (`shareable = True`): then load_task's."""
    shared = load_task(spec)
    return shared if getattr(shared, "shareable", False) else _load(spec, fresh=True)


def _load(spec: str, fresh: bool = False) -> Task:
    where, _, attribute = spec.rpartition(SPEC_SEPARATOR)
    try:
        if where.endswith(".py"):
            path = Path(where).resolve()
            if not path.is_file():
                raise ValueError(f"task {spec!r}: no Python file {where}")
            name = f"musel_task_{hashlib.sha256(str(path).encode()).hexdigest()[:12]}"  # one module per file
            module = None if fresh else sys.modules.get(name)
            if module is None:
                module_spec = importlib.util.spec_from_file_location(name, path)
                module = importlib.util.module_from_spec(module_spec)
                module_spec.loader.exec_module(module)
                if not fresh:
                    sys.modules[name] = module
        elif fresh:
            module = importlib.util.module_from_spec(importlib.util.find_spec(where))
            module.__spec__.loader.exec_module(module)
        else:
            module = importlib.import_module(where)
        found = getattr(module, attribute, None)
        if found is None:
            raise ValueError(f"task {spec!r}: {where} has no {attribute}")
        task = found() if isinstance(found, type) or (callable(found) and not hasattr(found, "execute")) else found
    except ValueError:
        raise
    except Exception as exc:  # noqa: BLE001: whatever the user's file raises becomes one line
        raise ValueError(f"task {spec!r}: cannot load {where}: {type(exc).__name__}: {exc}") from None
    missing = [name for name in ("name", "task_space", "config_hash", "execute", "close") if not hasattr(task, name)]
    if missing or not isinstance(task.task_space, TaskSpace):
        raise ValueError(f"task {spec!r}: not a musel_ros.task.Task (missing or wrong: "
                         f"{', '.join(missing) or 'task_space'})")
    return task


class PushTaskRef:
    """A push task: its WorldConfig says everything."""

    def __init__(self, task: str, arm_mode: str):
        self.world = WorldConfig(task=task, arm_mode=arm_mode)
        self.name = task

    def space(self) -> TaskSpace:
        return self.world.task_space()

    def config_hash(self) -> str:
        return self.world.config_hash()

    def scene(self) -> SceneRecord | None:
        return self.world.scene_record()

    def record(self) -> dict:
        return {"task_name": self.name, "world": to_dict(self.world), "world_hash": self.config_hash()}



class PluginTaskRef:
    """A task of your own, loaded from its spec (the loaded object is the task a run executes)."""

    def __init__(self, spec: str):
        self.spec = spec
        self.task = load_task(spec)
        self.name = self.task.name

    def space(self) -> TaskSpace:
        return self.task.task_space

    def config_hash(self) -> str:
        return self.task.config_hash()

    def scene(self) -> SceneRecord | None:
        return None

    def record(self) -> dict:
        return {"task_spec": self.spec, "task_name": self.name, "world_hash": self.config_hash()}


class ServedTaskRef:
    """The task the graph serves: its space and hash come from the graph (bind), nothing is known before."""

    def __init__(self):
        self.name, self._space, self._hash = SERVED, None, None

    def bind(self, name: str, space: TaskSpace, config_hash: str) -> None:
        self.name, self._space, self._hash = name, space, config_hash

    def space(self) -> TaskSpace | None:
        return self._space

    def config_hash(self) -> str | None:
        return self._hash

    def scene(self) -> SceneRecord | None:
        return None

    def record(self) -> dict:
        return {"task_served": self.name, "task_name": self.name, "world_hash": self._hash}


def task_ref(task: str, arm_mode: str = "full") -> PushTaskRef | PluginTaskRef | ServedTaskRef:
    """The TaskRef of a run's task; ValueError naming the push tasks when it is neither one nor a spec."""
    if is_spec(task):
        return PluginTaskRef(task)
    if task == SERVED:
        return ServedTaskRef()
    if task not in TASKS:
        raise ValueError(f"task must be one of {', '.join(TASKS)}, a task of your own as path/to/file.py:NAME or "
                         f"package.module:NAME, or {SERVED} (whatever the graph serves), got {task!r}")
    return PushTaskRef(task, arm_mode)
