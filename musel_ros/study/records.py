"""A study's records: the small part of each completed run (configuration, summary, metrics) in a folder laid out
as a study (<to>/runs/<run>/), so that a study of several sessions keeps what it has done in git.

A study's run folders hold logs of tens of MB each and are not committed; a session that ends may take them with it.
Their records are some kB each: committed after each part of a study, they let the next session, on any machine,
copy them back into the study folder (`musel-study run` then skips those runs as completed) and aggregate every part
together. Figures that read the logs (sampling histogram, boundary counts, LP profiles) draw only runs that still
have theirs.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable

from musel_ros.run.folder import RunFolder
from musel_ros.study.tables import RUNS_DIR, STUDY_FILE, completed_runs, read_study_file, write_study_file


def export_records(study_dir: Path, to: Path, out: Callable[[str], None] = print) -> int:
    """Copy the record of every completed run of study_dir into to/runs/<run>/ (replacing older copies), and the
    study's study.yaml with the timed parts of both folders; returns how many runs. StudyError when study_dir has
    no completed run."""
    runs = completed_runs(Path(study_dir), out, "export")
    for run in runs:
        RunFolder(run.path).copy_record(Path(to) / RUNS_DIR / run.run_id)
    _merge_study_file(Path(study_dir), Path(to))
    out(f"export: the records of {len(runs)} completed runs -> {Path(to) / RUNS_DIR}")
    return len(runs)


def _merge_study_file(source: Path, target: Path) -> None:
    """target's study.yaml becomes source's with the parts (timed invocations of `run`) of both, each once: a study
    exported part by part from several sessions keeps every part's timing."""
    if not (source / STUDY_FILE).exists():
        return
    record = read_study_file(source)
    parts = {part.get("started"): part for part in [*read_study_file(target).get("parts", []),
                                                    *record.get("parts", [])]}
    record["parts"] = sorted(parts.values(), key=lambda part: str(part.get("started")))
    write_study_file(target, record)
