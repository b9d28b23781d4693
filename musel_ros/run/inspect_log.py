"""musel-inspect: summarize a MUSEL run log (MCAP), complete or recovered from a killed run, and optionally export
its experiences.

Usage: musel-inspect RUN_DIR_OR_MCAP [--csv OUT.csv] [--reindex]
A run folder's log segments are all summarized (--csv exports the run's experiences over all of them; --reindex
repairs the segments a killed run left without their summary and rewrites the folder's rosbag2 metadata.yaml, as
`ros2 bag reindex` does, so that bag tools open it without a --resume); another
directory is searched for *.mcap files (--csv then needs exactly one). Needs no ROS: rclpy is never
imported. A missing or unreadable file exits with status 1 and one line on stderr; a usage error with status 2.
"""
from __future__ import annotations

import csv
import sys
from datetime import datetime, timezone
from pathlib import Path

from musel_ros.command_line import OneLineParser
from musel_ros.log import reader
from musel_ros.run.folder import RunFolder

PROG = "musel-inspect"


class InspectError(Exception):
    pass


def find_logs(target: Path) -> list[Path]:
    if target.is_dir():
        logs = RunFolder(target).log_segments() or sorted(target.glob("*.mcap")) or sorted(target.glob("*/*.mcap"))
        if not logs:
            raise InspectError(f"{target}: no .mcap file in this directory")
        return logs
    if not target.exists():
        raise InspectError(f"{target}: no such file or directory")
    return [target]


def _time(ns: int) -> str:
    return datetime.fromtimestamp(ns / 1e9, tz=timezone.utc).isoformat(timespec="milliseconds").replace("+00:00", "Z")


def _size(n: int) -> str:
    return f"{n} B" if n < 1024 else f"{n / 1024:.1f} KiB" if n < 1024 ** 2 else f"{n / 1024 ** 2:.1f} MiB"


def summary(contents: reader.LogContents) -> str:
    lines = [f"file:        {contents.path} ({_size(contents.file_size)})"]
    if contents.complete:
        lines.append("status:      complete")
    else:
        lines.append(f"status:      recovered (no valid summary; read {contents.valid_bytes} of {contents.file_size} "
                     f"bytes by scanning: {contents.error})")
    if contents.profile or contents.library:
        lines.append(f"profile:     {contents.profile or '-'} (writer: {contents.library or '-'})")
    start, end = contents.start_ns, contents.end_ns
    if start is None:
        lines.append("time span:   no messages")
    else:
        lines.append(f"time span:   {_time(start)} .. {_time(end)} ({(end - start) / 1e9:.3f} s)")
    lines.append(f"messages:    {len(contents.messages)}"
                 + (f" ({contents.undecodable} could not be decoded)" if contents.undecodable else ""))
    topics = contents.topics
    if topics:
        lines.append("topics:")
        width = max(len(t) for t in topics)
        type_width = max(len(info.type) for info in topics.values())
        for topic, info in topics.items():
            lines.append(f"  {topic:<{width}}  {info.type:<{type_width}}  {info.count:>7}")
    rows = reader.experiences_table(contents)
    text = f"experiences: {len(rows)}"
    if rows:
        iterations = [r["iteration"] for r in rows]
        strategies = sorted({r["strategy"] for r in rows})
        text += f" (iterations {min(iterations)}..{max(iterations)}; strategy {', '.join(strategies)})"
    lines.append(text)
    if contents.config:
        lines.append("run configuration:")
        import yaml

        dumped = yaml.safe_dump(contents.config, sort_keys=False, default_flow_style=False).rstrip("\n")
        lines.extend("  " + line for line in dumped.splitlines())
    else:
        lines.append("run configuration: none recorded")
    return "\n".join(lines)


def write_csv(rows: list[dict], out: Path) -> None:
    """One column per scalar of a row (the task's input and effect dimensions by name; the `input` and `effect`
    lists repeat them and are left out)."""
    columns = [name for name in (rows[0] if rows else reader.EXPERIENCE_COLUMNS) if name not in ("input", "effect")]
    with open(out, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)


def main(argv=None) -> int:
    parser = OneLineParser(prog=PROG, description=__doc__.splitlines()[0])
    parser.add_argument("target", metavar="RUN_DIR_OR_MCAP", type=Path)
    parser.add_argument("--csv", metavar="OUT.csv", type=Path, help="export the experiences table")
    parser.add_argument("--reindex", action="store_true",
                        help="make a run folder a complete rosbag2 bag again: repair killed segments, metadata.yaml")
    args = parser.parse_args(argv)
    try:
        logs = find_logs(args.target)
        run = RunFolder(args.target) if args.target.is_dir() and RunFolder(args.target).log_segments() else None
        if args.reindex:
            if run is None:
                raise InspectError(f"{args.target}: --reindex needs a run folder (one with experiences.mcap)")
            repaired = run.reindex()
            print(f"reindexed {run.path}: {len(logs)} segment(s), {len(repaired)} repaired"
                  + "".join(f"\n  repaired {p.name}" for p in repaired))
        if args.csv and run is None and len(logs) != 1:
            raise InspectError(f"{args.target}: {len(logs)} .mcap files; --csv needs exactly one (name the file)")
        rows = []
        for i, log in enumerate(logs):
            try:
                contents = reader.read_log(log)
            except reader.LogError as exc:
                raise InspectError(str(exc)) from None
            if i:
                print()
            print(summary(contents))
            rows = reader.experiences_table(contents)
        if args.csv:
            if run is not None:  # every segment, later ones superseding an unfinished tail
                rows = run.experiences()
            try:
                write_csv(rows, args.csv)
            except OSError as exc:
                raise InspectError(f"{args.csv}: cannot write: {exc.strerror or exc}") from None
            print(f"wrote {len(rows)} experiences to {args.csv}")
    except InspectError as exc:
        print(f"{PROG}: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
