"""The model a run learned, for use after the run: a run folder keeps it as model.pt (written at the run's end and
at each stop, musel_ros.run.execute), and `load_run` gives it back in Python, predicting exactly as the learner did
at that moment. `musel-model` (musel_ros.run.model_cli) and `model_node` (learner_node.model_node) serve it from
the command line and over ROS.

    from musel_ros.run import load_run
    model = load_run("runs/20261221-120000-one_sphere-musel-s0")
    prediction = model.predict(raw)      # raw: rows of the task's inputs; .mean, .std (per effect), .sigma
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from musel_ros.run.folder import MISSING, RunFolder

if TYPE_CHECKING:
    from musel_ros.model.family import EffectLearner


def load_run(folder: str | Path) -> EffectLearner:
    """The model of the run at `folder`. ValueError, one line, for a folder that is not a run, a run that kept no
    model, and a checkpoint that is truncated, damaged or of another version."""
    run = RunFolder(folder)
    if run.status() == MISSING or not run.path.is_dir():
        raise ValueError(f"{run.path}: no such run folder")
    try:
        run.config()
    except (OSError, ValueError, yaml.YAMLError) as exc:
        raise ValueError(f"{run.path}: not a run folder (no readable config.yaml: {type(exc).__name__})") from None
    if not run.model_path.is_file():
        raise ValueError(f"{run.path}: the run kept no model ({run.model_path.name} is missing: it ended before "
                         "its first experience, or ran before runs kept their model)")
    from musel_ros.model import families  # torch: only once the folder is a run with a model (a refusal is quick)

    return families.load(run.model_path)
