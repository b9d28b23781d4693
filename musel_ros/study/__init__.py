"""Experiment studies (paper Sec. 4): many isolated runs of Algorithm 1, their aggregate, and the paper's figures.

The ROS-free logic behind `musel-study` (docs/STUDIES.md), one module a concern:
presets (what a study runs), estimate (its wall time), runner (running it, resumably), aggregate (RMSE mean/SEM and
AUC per task x strategy), analysis (boundary band, sampling histograms, LP profiles), figures (the paper's figures).
Every run folder is read through musel_ros.run.folder.RunFolder, so a resumed run's later log segments count.
"""
from __future__ import annotations


class StudyError(Exception):
    """Bad input or a study folder that cannot be used; the CLI prints it as one line."""
