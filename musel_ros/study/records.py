"""A study's records: the small part of each completed run (configuration, summary, metrics) in a folder laid out
as a study (<to>/runs/<run>/), so that a study of several sessions keeps what it has done in git.

A study's run folders hold logs of tens of MB each and are not committed; a session that ends may take them with it.
Their records are some kB each: committed after each part of a study, they let the next session, on any machine,
copy them back into the study folder (`study.py run` then skips those runs as completed) and aggregate every part
together. Figures that read the logs (sampling histogram, boundary counts, LP profiles) draw only runs that still
have theirs.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable

from musel_ros.run.folder import RunFolder
from musel_ros.study.tables import RUNS_DIR, completed_runs


def export_records(study_dir: Path, to: Path, out: Callable[[str], None] = print) -> int:
    """Copy the record of every completed run of study_dir into to/runs/<run>/ (replacing older copies); returns
    how many. StudyError when study_dir has no completed run."""
    runs = completed_runs(Path(study_dir), out, "export")
    for run in runs:
        RunFolder(run.path).copy_record(Path(to) / RUNS_DIR / run.run_id)
    out(f"export: the records of {len(runs)} completed runs -> {Path(to) / RUNS_DIR}")
    return len(runs)
