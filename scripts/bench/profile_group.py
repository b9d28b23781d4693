#!/usr/bin/env python3
"""Where a lockstep group's wall time goes: one real group of a study, timed by phase (issue 39, item 1).

Why: results/bench_study.json prices a run-iteration of a group of 10 from its phases timed apart (train, select,
push, eval), but a real group costs about twice that. This profile times a real group as a study runs it and
splits its whole wall clock into phases, so the difference shows where it is.

    .venv/bin/python scripts/bench/profile_group.py [--runs 10] [--n-iter 500] [--strategy musel]
        [--out results/profile_group_<R>x<N>.json] [--cprofile FILE]

What runs: the paper preset's runs (musel_ros.study.presets) of task one_sphere and one strategy, seeds 0..R-1,
n_iter N, the preset's evaluation cadence, formed into one group (musel_ros.study.groups.form_groups), its test grid
prepared as a study prepares it, then started as musel_ros.study.local_pool starts a group: a process running
`musel-run --group SPEC` (musel_ros.orchestrator) with the study's environment (RUN_ENV: one BLAS/torch thread),
its output into a log. The differences: no session of its own (Ctrl-C reaches it), and the process starts through
this script (`--child`), which wraps the product's functions at their boundaries (monkeypatching here; the product
is unchanged) before it calls the orchestrator's entry point. Run folders and the log go to a temporary folder,
removed afterwards.

How it times: each wrapper records (time.perf_counter, time.thread_time, label) into its thread's arrays when a
call begins and ends, so each thread of the group process (the main thread and one per run) is at every instant in
one state: the innermost wrapped call it is in, `waiting` (in Rendezvous.call, the batched call computed by another
member; in Turns.take, another member's turn, musel_ros.run.lockstep; the main thread waiting for its runs) or ended. The parent measures the process from spawn to exit.

How the wall clock is shared (the critical path): at every instant, the wall time is shared equally among the
threads that are not waiting; with n such threads, c of them in label L, L gets dt * c / n. So
  - the labels' seconds sum to the wall exactly: concurrent threads are never counted twice;
  - a batched computation (training round, training errors, prediction), which runs while every other member waits
    at the rendezvous, gets all of its wall time;
  - members' own code that runs side by side (pushes, selection's finish, log writing, on 2 cores and one GIL) shares
    the wall by how many threads are in each phase: each thread's fair share of the interpreter. Each label's CPU
    seconds (thread_time, summed over threads) are recorded beside it to show how far that holds.
Splitting each lockstep step by its slowest member instead would charge to that member's phase the time it waited
for the GIL while the others ran other phases. An instant at which no thread is active while members wait at the
rendezvous is the rendezvous' own cost (wake-ups); the interpreter's start (spawn to the child's first event) and
exit (after the events are saved) are the process's. "accounted" is the share of the wall in named phases: all but
the loop's own code between its phases (its records, failure count, budget), the main thread outside every wrapped
call, and instants with no thread in any state.

The JSON: the command, commit, machine and wall; per phase (the label's part before its colon) and per label its
seconds, share of the wall, ms per run-iteration and CPU seconds; structure_s: the wall by what the threads did
(the main thread alone: start and end; one batched computation while the other members wait; members on their own,
side by side; nobody active); active_threads_s: the wall by how many threads were active; per thread its active,
waiting and CPU seconds in each state.

World processes (the group's default, musel_ros.world.process): a member's "push" is then the time it waits for
its world's process to push, and that CPU is the world processes' (cpu.world_processes_s, beside the group
process's own); --no-world-processes keeps the worlds in the group's process, as before.

Overhead: a wrapped call costs a few microseconds (measured at the start: "profiler" in the JSON), some 30 calls
per run-iteration: well under 1 % of a run-iteration. The events are saved after the run (that time is reported
apart).
--cprofile FILE also profiles every thread with cProfile (merged into FILE, for pstats); that slows the group's
Python code down, so the phase table of such a run is not the group's.
"""
from __future__ import annotations

import argparse
import cProfile
import inspect
import json
import os
import platform
import shlex
import subprocess
import sys
import tempfile
import threading
import time
from array import array
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CHILD = "--child"
PROGRESS_EVERY_S = 60.0
CALIBRATION_CALLS = 20000

ENDED = "(ended)"                                         # label 0: a thread before its first or after its last call
EVALUATION = "evaluation: RMSE and the rest"
WAITING = ("rendezvous: waiting", "process: main thread waits for the runs", "turn: waiting for it")
IN_EVALUATION = {"select: sigma predict (batched)": "evaluation: predict (batched: test grid, stop set)"}
INTERPRETER_START, SAVING, EXIT = "process: interpreter start", "profiler: saving events", "process: exit"
WAKE_UP, NOBODY = "rendezvous: nobody active (wake-ups)", "unaccounted: no thread active"
MAIN_BASE = "unaccounted: main thread outside the phases"
UNACCOUNTED = "unaccounted"                              # the category of the labels that "accounted" leaves out

# (module, function or Class.method, label): the label's category is what precedes its colon.
HOOKS = (
    ("musel_ros.run.in_process", "InProcessBackend.execute", "push"),
    ("musel_ros.run.lockstep", "LockstepGroup.train", "train: round (batched)"),
    ("musel_ros.run.in_process", "InProcessBackend.train", "train: member side"),
    ("musel_ros.run.in_process", "InProcessBackend.add", "train: add samples"),
    ("musel_ros.run.in_process", "InProcessBackend.select", "select: member side"),
    ("musel_ros.selection.selector", "Selector.begin", "select: candidates"),
    ("musel_ros.run.lockstep", "LockstepGroup.predict", "select: sigma predict (batched)"),
    ("musel_ros.selection.selector", "Selector.finish", "select: finish (distances, ranking)"),
    ("musel_ros.run.lockstep", "LockstepGroup.training_errors", "LP: training errors (batched)"),
    ("musel_ros.selection.selector", "Selector.observe", "LP: update"),
    ("musel_ros.selection.learning_progress", "LearningProgress.__call__", "LP: candidates' LP"),
    ("musel_ros.run.in_process", "learning_progress_record", "LP: snapshot record"),
    ("musel_ros.run.measures", "Measures.evaluate", EVALUATION),
    ("musel_ros.run.writer", "RunWriter.__call__", "log writing: run writer"),
    ("musel_ros.ros.convert", "RecordCodec.encode", "log writing: build messages"),
    ("musel_ros.ros.convert", "RecordCodec.serialize", "log writing: serialize (CDR)"),
    ("musel_ros.log.writer", "McapWriter.write", "log writing: MCAP write"),
    ("musel_ros.log.writer", "McapWriter.flush", "log writing: flush"),
    ("musel_ros.run.folder", "RunFolder.append_metrics", "log writing: metrics.csv"),
    ("musel_ros.ros.markers", "scene_markers", "markers: scene"),
    ("musel_ros.ros.markers", "iteration_markers", "markers: iteration"),
    ("musel_ros.ros.markers", "learning_progress_markers", "markers: LP"),
    ("musel_ros.run.lockstep", "execute", "run start and end: folder, config, writer"),
    ("musel_ros.run.writer", "RunWriter.close", "run start and end: close log"),
    ("musel_ros.run.writer", "plot_rmse", "run start and end: rmse.png"),
    ("musel_ros.run.in_process", "InProcessBackend.save_model", "run start and end: save model"),
    ("musel_ros.run.execute", "_summarize", "run start and end: summary.yaml"),
    ("musel_ros.run.execute", "run_loop", "unaccounted: loop outside the phases"),
    ("musel_ros.orchestrator", "main", "process: parsing and records"),
    ("musel_ros.orchestrator", "run_grid", "process: test grid load"),
    ("musel_ros.run.lockstep", "LockstepGroup.__init__", "process: worlds and models"),
    ("musel_ros.run.lockstep", "LockstepGroup.close", "process: close worlds"),
    ("musel_ros.run.lockstep", "Rendezvous.call", WAITING[0]),
    ("musel_ros.run.lockstep", "run_group", WAITING[1]),
    ("musel_ros.run.lockstep", "Turns.take", WAITING[2]),
)


def category(label: str) -> str:
    return label.split(":")[0]


# -- the group process (--child): the events ------------------------------------------------------------------------

class Track:
    """One thread's events: at times[i] (its CPU time cpu[i]) the thread entered state labels[i]."""

    def __init__(self, name: str, profile: bool):
        self.name, self.stack = name, []
        self.times, self.cpu, self.labels = array("d"), array("d"), array("H")
        self.profile = cProfile.Profile() if profile else None
        if self.profile:
            self.profile.enable()

    def enter(self, label: int) -> None:
        self.stack.append(label)
        self.times.append(time.perf_counter())
        self.cpu.append(time.thread_time())
        self.labels.append(label)

    def leave(self) -> None:
        self.stack.pop()
        self.times.append(time.perf_counter())
        self.cpu.append(time.thread_time())
        self.labels.append(self.stack[-1] if self.stack else 0)
        if self.profile and not self.stack:
            self.profile.disable()


class Timeline:
    """Every thread's Track, and the wrappers that fill them."""

    def __init__(self, profile: bool):
        self.labels, self.tracks, self.profile = [ENDED], [], profile
        self._local, self._lock = threading.local(), threading.Lock()

    def label_id(self, label: str) -> int:
        if label not in self.labels:
            self.labels.append(label)
        return self.labels.index(label)

    def current(self) -> Track:
        try:
            return self._local.track
        except AttributeError:
            track = self._local.track = Track(threading.current_thread().name, self.profile)
            with self._lock:
                self.tracks.append(track)
            return track

    def timed(self, function, label: str):
        """function, its calls recorded as `label` (IN_EVALUATION's other label within an evaluation)."""
        plain, there = self.label_id(label), self.label_id(IN_EVALUATION.get(label, label))
        evaluation, current = self.label_id(EVALUATION), self.current

        def recorded(*args, **kwargs):
            track = current()
            track.enter(plain if there == plain or evaluation not in track.stack else there)
            try:
                return function(*args, **kwargs)
            finally:
                track.leave()
        return recorded

    def install(self) -> None:
        import importlib

        for module_name, name, label in HOOKS:
            owner = importlib.import_module(module_name)
            *path, attribute = name.split(".")
            for part in path:
                owner = getattr(owner, part)
            wrapped = self.timed(getattr(owner, attribute), label)
            static = isinstance(inspect.getattr_static(owner, attribute), staticmethod)
            setattr(owner, attribute, staticmethod(wrapped) if static else wrapped)

    def calibrate(self) -> float:
        """Seconds a wrapped call adds (recorded as profiler labels)."""
        def nothing():
            return None
        probe = self.timed(nothing, "profiler: probe")
        started = time.perf_counter()
        for _ in range(CALIBRATION_CALLS):
            nothing()
        bare = time.perf_counter() - started
        started = time.perf_counter()
        for _ in range(CALIBRATION_CALLS):
            probe()
        return (time.perf_counter() - started - bare) / CALIBRATION_CALLS

    def save(self, folder: Path, call_s: float, cprofile: Path | None) -> None:
        """The events as arrays (times, cpu, labels, track per event) and meta.json, written last."""
        import resource

        import numpy as np

        usage = resource.getrusage(resource.RUSAGE_SELF)
        worlds = resource.getrusage(resource.RUSAGE_CHILDREN)  # the world processes, ended by the group's close
        for field in ("times", "cpu", "labels"):
            np.save(folder / f"{field}.npy", np.concatenate([np.asarray(getattr(t, field)) for t in self.tracks]))
        np.save(folder / "track.npy", np.concatenate([np.full(len(t.times), i, dtype=np.uint16)
                                                      for i, t in enumerate(self.tracks)]))
        if cprofile is not None:
            import pstats

            pstats.Stats(*[t.profile for t in self.tracks]).dump_stats(cprofile)
        meta = {"labels": self.labels, "tracks": [t.name for t in self.tracks], "call_s": call_s,
                "calibration_events": 2 * CALIBRATION_CALLS + 2, "process_cpu_s": usage.ru_utime + usage.ru_stime,
                "world_processes_cpu_s": worlds.ru_utime + worlds.ru_stime,
                "saved": time.perf_counter()}
        (folder / "meta.json").write_text(json.dumps(meta))


def child(argv: list[str]) -> int:
    """The group process: `--child EVENTS_DIR [--cprofile FILE] -- <musel-run arguments>`."""
    from musel_ros import numerics

    numerics.pin_process()  # what entry_point does first: a re-executed process starts its events anew
    split = argv.index("--")
    parser = argparse.ArgumentParser(prog=f"profile_group.py {CHILD}")
    parser.add_argument("events", type=Path)
    parser.add_argument("--cprofile", type=Path)
    options = parser.parse_args(argv[:split])
    timeline = Timeline(profile=options.cprofile is not None)
    main_thread = timeline.current()
    main_thread.enter(timeline.label_id(MAIN_BASE))
    main_thread.enter(timeline.label_id("profiler: calibration"))
    call_s = timeline.calibrate()
    main_thread.leave()
    main_thread.enter(timeline.label_id("process: imports"))
    timeline.install()
    from musel_ros import orchestrator
    main_thread.leave()
    sys.argv = ["musel-run", *argv[split + 1:]]
    try:
        orchestrator.entry_point()
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else int(exc.code is not None)
    main_thread.leave()
    timeline.save(options.events, call_s, options.cprofile)
    return code


# -- the profiler (parent): run the group, share its wall clock -------------------------------------------------------

def share_wall(events: dict, labels: list[str], names: list[str]) -> tuple[dict, dict, dict]:
    """({label: seconds}, {structure: seconds}, {active threads: seconds}) over the events' span: every instant
    shared equally among the threads not waiting (the module docstring)."""
    import numpy as np

    waiting, rendezvous = {labels.index(w) for w in WAITING}, labels.index(WAITING[0])  # labels has every hook's
    batched = {i for i, label in enumerate(labels) if "(batched" in label}
    main = names.index("MainThread")
    order = np.argsort(events["times"], kind="stable")
    times, tracks, states = (events[f][order].tolist() for f in ("times", "track", "labels"))
    state = [0] * len(names)
    active: dict[int, int] = {}           # label -> threads in it, of those neither waiting nor ended
    n_active = n_at_rendezvous = 0
    seconds, structure, concurrency = {}, {}, {}
    previous = times[0]
    for now, track, new in zip(times, tracks, states):
        dt = now - previous
        if dt > 0:
            if n_active:
                for label, count in active.items():
                    seconds[labels[label]] = seconds.get(labels[label], 0.0) + dt * count / n_active
                if n_active == 1 and state[main] in active:
                    kind = "main thread alone (start and end of the process)"
                elif n_active == 1 and next(iter(active)) in batched:
                    kind = "one batched computation (the other members wait)"
                else:
                    kind = "members on their own (side by side)"
            else:
                kind = WAKE_UP if n_at_rendezvous else NOBODY
                seconds[kind] = seconds.get(kind, 0.0) + dt
            structure[kind] = structure.get(kind, 0.0) + dt
            concurrency[n_active] = concurrency.get(n_active, 0.0) + dt
            previous = now
        old = state[track]
        n_at_rendezvous += (new == rendezvous) - (old == rendezvous)
        if old and old not in waiting:
            n_active -= 1
            active[old] -= 1
            if not active[old]:
                del active[old]
        if new and new not in waiting:
            n_active += 1
            active[new] = active.get(new, 0) + 1
        state[track] = new
    return seconds, structure, concurrency


def per_thread(events: dict, labels: list[str], names: list[str]) -> tuple[dict, dict]:
    """({thread: its wall and CPU seconds per state}, {label: CPU seconds over all threads})."""
    import numpy as np

    threads, cpu = {}, np.zeros(len(labels))
    for index, name in enumerate(names):
        mine = events["track"] == index
        times, cpus, states = events["times"][mine], events["cpu"][mine], events["labels"][mine][:-1]
        wall = np.bincount(states, np.diff(times), len(labels))
        spent = np.bincount(states, np.diff(cpus), len(labels))
        cpu += spent
        waiting = sum(wall[labels.index(w)] for w in WAITING)
        threads[name] = {"active_s": float(wall[1:].sum() - waiting), "waiting_s": float(waiting),
                         "cpu_s": float(spent.sum()),
                         "states": {labels[i]: {"s": round(float(wall[i]), 4), "cpu_s": round(float(spent[i]), 4)}
                                    for i in np.flatnonzero(wall[1:] > 0) + 1}}
    return threads, {label: float(c) for label, c in zip(labels, cpu)}


def processor_name() -> str:
    """The CPU's model name (platform.processor() is empty on Linux)."""
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.machine()


def run_group_process(command: list[str], log_path: Path, n_iter: int) -> tuple[int, float, float]:
    """(exit status, spawn time, exit time) of the group process, its output into log_path as a study's; a line
    on the group's progress every PROGRESS_EVERY_S."""
    from musel_ros.study.groups import RUN_ENV, last_progress

    with open(log_path, "w") as log:
        spawned = time.perf_counter()
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env={**os.environ, **RUN_ENV})
        try:
            while True:
                try:
                    rc = process.wait(timeout=PROGRESS_EVERY_S)
                    break
                except subprocess.TimeoutExpired:
                    at = last_progress(log_path)
                    print(f"  {time.perf_counter() - spawned:6.0f} s: iteration {at[0] if at else 0}/{n_iter}",
                          flush=True)
        except KeyboardInterrupt:  # the group got the Ctrl-C too: let it close its logs
            process.wait()
            raise
        return rc, spawned, time.perf_counter()


def phase_row(seconds: float, cpu_s: float, wall: float, run_iterations: int) -> dict:
    return {"s": round(seconds, 4), "share": round(seconds / wall, 5),
            "ms_per_run_iteration": round(1e3 * seconds / run_iterations, 4), "cpu_s": round(cpu_s, 4)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=10, help="runs in the group (seeds 0..R-1)")
    parser.add_argument("--n-iter", type=int, default=500, help="iterations of each run")
    parser.add_argument("--strategy", default="musel")
    parser.add_argument("--out", type=Path, help="default: results/profile_group_<R>x<N>.json (with "
                                                  "--no-world-processes: ..._in_group_process.json)")
    parser.add_argument("--cprofile", type=Path, help="also cProfile every thread into this file (slows it down)")
    parser.add_argument("--world-processes", action=argparse.BooleanOptionalAction, default=True,
                        help="the group's push worlds in processes of their own (musel-run --group's default)")
    args = parser.parse_args(argv)
    import numpy as np

    from musel_ros.provenance import code_record
    from musel_ros.run.folder import COMPLETED, RunFolder
    from musel_ros.study.groups import RUN_ENV, form_groups, group_command, group_spec
    from musel_ros.study.plan import prepare_grids
    from musel_ros.study.presets import customize, get_preset, run_id

    out = args.out or REPO / "results" / (f"profile_group_{args.runs}x{args.n_iter}"
                                          f"{'' if args.world_processes else '_in_group_process'}.json")
    paper = customize(get_preset("paper"), tasks=["one_sphere"], strategies=[args.strategy], seeds=args.runs,
                      n_iter=args.n_iter)
    [group] = form_groups(paper.runs(), args.runs, workers=1)
    prepare_grids(group, workers=2)  # as a study does before its groups (a no-op when cached)
    load_start, code = os.getloadavg()[0], code_record()  # the code as it starts (edits later do not count)
    with tempfile.TemporaryDirectory(prefix="profile_group-") as tmp:
        tmp = Path(tmp)
        spec, runs_dir, events_dir = tmp / "group-0.yaml", tmp / "runs", tmp / "events"
        events_dir.mkdir()
        spec.write_text(group_spec(group))
        study_command = group_command(spec, runs_dir)
        assert study_command[1:3] == ["-m", "musel_ros.orchestrator"], study_command
        command = [sys.executable, str(Path(__file__).resolve()), CHILD, str(events_dir),
                   *(["--cprofile", str(args.cprofile.resolve())] if args.cprofile else []), "--", *study_command[3:],
                   *([] if args.world_processes else ["--no-world-processes"])]
        print(f"profiling a lockstep group of {args.runs} x {args.n_iter} iterations ({args.strategy}, one_sphere)",
              flush=True)
        rc, spawned, exited = run_group_process(command, tmp / "group-0.log", args.n_iter)
        log_tail = (tmp / "group-0.log").read_text().splitlines()[-5:]
        if rc != 0:
            print("\n".join(log_tail), file=sys.stderr)
            print(f"the group process exited with status {rc}", file=sys.stderr)
            return 1
        completed = sum(RunFolder(runs_dir / run_id(c)).status() == COMPLETED for c in group)
        meta = json.loads((events_dir / "meta.json").read_text())
        events = {f: np.load(events_dir / f"{f}.npy") for f in ("times", "cpu", "labels", "track")}

    labels, names = meta["labels"], meta["tracks"]
    seconds, structure, concurrency = share_wall(events, labels, names)
    first, last = float(events["times"].min()), float(events["times"].max())
    outside = {INTERPRETER_START: first - spawned, SAVING: meta["saved"] - last, EXIT: exited - meta["saved"]}
    seconds.update(outside)
    structure["process outside its threads' events (interpreter start, saving, exit)"] = sum(outside.values())
    threads, cpu = per_thread(events, labels, names)
    wall, run_iterations = exited - spawned, args.runs * args.n_iter
    by_label = {label: phase_row(s, cpu.get(label, 0.0), wall, run_iterations)
                for label, s in sorted(seconds.items(), key=lambda item: -item[1])}
    phases: dict[str, dict] = {}
    for label, s in seconds.items():
        phase = phases.setdefault(category(label), {"s": 0.0, "cpu_s": 0.0})
        phase["s"] += s
        phase["cpu_s"] += cpu.get(label, 0.0)
    phases = {name: phase_row(p["s"], p["cpu_s"], wall, run_iterations)
              for name, p in sorted(phases.items(), key=lambda item: -item[1]["s"])}
    unaccounted = phases.get(UNACCOUNTED, {"s": 0.0})["s"]
    n_events = len(events["times"]) - meta["calibration_events"]
    report = {
        "what": "one lockstep group of a study (musel-run --group, the study's environment), its wall time shared "
                "by phase: every instant equally among the threads not waiting (scripts/bench/profile_group.py)",
        "command": shlex.join(sys.orig_argv),
        "code": code,
        "machine": {"cpus": os.cpu_count(), "processor": processor_name(), "platform": platform.platform(),
                    "python": platform.python_version(), "load_1min_start": load_start,
                    "load_1min_end": os.getloadavg()[0]},
        "group": {"task": "one_sphere", "strategy": args.strategy, "runs": args.runs, "seeds": [c.seed for c in group],
                  "n_iter": args.n_iter, "eval_every": group[0].eval_every, "m_init": group[0].m_init,
                  "k": group[0].k, "arm_mode": group[0].arm_mode, "environment": RUN_ENV,
                  "world_processes": args.world_processes,
                  "process": shlex.join(study_command), "runs_completed": completed, "log_tail": log_tail},
        "wall_s": wall, "run_iterations": run_iterations, "ms_per_run_iteration": 1e3 * wall / run_iterations,
        "accounted": 1 - unaccounted / wall,
        "accounted_is": "the share of wall_s outside phase 'unaccounted' (the loop's own code between its phases, "
                        "the main thread outside every wrapped call, instants with no thread active)",
        "phases": phases,
        "labels": by_label,
        "structure_s": dict(sorted(structure.items(), key=lambda item: -item[1])),
        "active_threads_s": {str(n): s for n, s in sorted(concurrency.items())},
        "cpu": {"process_s": meta["process_cpu_s"], "threads_s": sum(cpu.values()),
                "world_processes_s": meta["world_processes_cpu_s"],
                "per_wall_second": (meta["process_cpu_s"] + meta["world_processes_cpu_s"]) / wall},
        "profiler": {"events": n_events, "wrapped_call_us": 1e6 * meta["call_s"],
                     "estimated_overhead_s": n_events / 2 * meta["call_s"], "saving_s": outside[SAVING],
                     "cprofile": str(args.cprofile) if args.cprofile else None},
        "threads": threads,
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(report, indent=1) + "\n")
    print(f"\nwall {wall:.1f} s = {report['ms_per_run_iteration']:.1f} ms per run-iteration "
          f"({args.runs} runs x {args.n_iter} iterations), accounted {100 * report['accounted']:.1f} %, "
          f"{completed}/{args.runs} runs completed")
    print(f"{'phase':56} {'s':>9} {'share':>7} {'ms/run-it':>10} {'CPU s':>9}")
    for name, phase in phases.items():
        print(f"{name:56} {phase['s']:9.2f} {100 * phase['share']:6.1f}% {phase['ms_per_run_iteration']:10.3f} "
              f"{phase['cpu_s']:9.2f}")
        for label, r in by_label.items():
            if category(label) == name and label != name:
                print(f"  {label[len(name) + 2:]:54} {r['s']:9.2f} {100 * r['share']:6.1f}% "
                      f"{r['ms_per_run_iteration']:10.3f} {r['cpu_s']:9.2f}")
    print("structure: " + ", ".join(f"{kind} {s:.2f} s" for kind, s in report["structure_s"].items()))
    profiler = report["profiler"]
    print(f"CPU: {report['cpu']['per_wall_second']:.2f} cores busy on average; profiler: {n_events} events, "
          f"{profiler['wrapped_call_us']:.2f} us a wrapped call (~{profiler['estimated_overhead_s']:.2f} s)")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(child(sys.argv[2:]) if sys.argv[1:2] == [CHILD] else main())
