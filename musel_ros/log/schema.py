"""Message definitions and channel metadata of the run log in the ROS 2 (rosbag2) MCAP layout.

One Schema per message type named ``pkg/msg/Type`` with encoding ``ros2msg`` whose data is the type's .msg text
followed by every non-builtin dependency, each after a line of 80 ``=`` and a line ``MSG: pkg/msg/Type`` (rosbag2's
order: the dependencies of a type sorted by name, depth first, each once); channels carry the metadata
``offered_qos_profiles`` (a YAML list of QoS profiles in the Jazzy, version 9, spelling: ``history: keep_last`` ...)
and ``topic_type_hash`` (the RIHS01 hash from the interface's .json, or ""). No ROS needed: the .msg files are
found in the installed share directories.
"""
from __future__ import annotations

import importlib.util
import json
import os
import re
import sys
from pathlib import Path
from typing import Any, Sequence

import yaml

MSG_SEPARATOR = "=" * 80

_INFINITE_DURATION = {"sec": 9223372036, "nsec": 854775807}
DEFAULT_QOS = {
    "history": "keep_last",
    "depth": 10,
    "reliability": "reliable",
    "durability": "volatile",
    "deadline": dict(_INFINITE_DURATION),
    "lifespan": dict(_INFINITE_DURATION),
    "liveliness": "automatic",
    "liveliness_lease_duration": dict(_INFINITE_DURATION),
    "avoid_ros_namespace_conventions": False,
}

_PRIMITIVE_TYPES = frozenset({
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32",
    "int64", "uint64", "string", "wstring",
})
_REPO_MSG_DIR = Path(__file__).resolve().parents[2] / "musel_msgs_py" / "msg"


def normalize_type_name(type_name: str) -> str:
    """``pkg/Type`` or ``pkg/msg/Type`` -> ``pkg/msg/Type``."""
    parts = type_name.strip().split("/")
    if len(parts) == 2:
        return f"{parts[0]}/msg/{parts[1]}"
    if len(parts) == 3 and all(parts):
        return type_name.strip()
    raise ValueError(f"not a message type name: {type_name!r}")


def message_type_name(msg_or_type: Any) -> str:
    """``musel_msgs/msg/Experience`` for an rclpy message (or its class): package/interface kind/class name."""
    cls = msg_or_type if isinstance(msg_or_type, type) else type(msg_or_type)
    module = cls.__module__.split(".")
    if len(module) < 2 or module[1] not in ("msg", "srv", "action"):
        raise TypeError(f"{cls.__module__}.{cls.__qualname__} is not a generated ROS 2 interface class")
    return f"{module[0]}/{module[1]}/{cls.__name__}"


def _share_dirs(package: str) -> list[Path]:
    """Candidate ``share/<package>`` directories, most authoritative first."""
    dirs: list[Path] = []
    if os.environ.get("AMENT_PREFIX_PATH"):
        try:
            from ament_index_python.packages import get_package_share_directory

            dirs.append(Path(get_package_share_directory(package)))
        except Exception:  # not installed, or the package is not in the index
            pass
    try:
        spec = importlib.util.find_spec(package)  # locates the Python package without importing it
    except (ImportError, ValueError):
        spec = None
    if spec is not None and spec.origin:
        # <prefix>/lib/python3.X/site-packages/<package>/__init__.py -> <prefix>/share/<package>
        for ancestor in Path(spec.origin).resolve().parents:
            candidate = ancestor / "share" / package
            if candidate.is_dir():
                dirs.append(candidate)
                break
    dirs.append(Path(sys.prefix) / "share" / package)
    return dirs


def find_msg_file(type_name: str, search_dirs: Sequence[Path] | None = None) -> Path:
    """Path of the .msg file of ``pkg/msg/Type``.

    With ``search_dirs``, only ``<dir>/<pkg>/msg/<Type>.msg`` in those directories (share-like roots) is looked at;
    otherwise the package's installed share directory (ament index, the directory next to the Python package, the
    interpreter prefix) and, for musel_msgs, the repository's ``musel_msgs_py/msg``.
    """
    package, _, name = normalize_type_name(type_name).split("/")
    if search_dirs is not None:
        candidates = [Path(d) / package / "msg" / f"{name}.msg" for d in search_dirs]
    else:
        candidates = [d / "msg" / f"{name}.msg" for d in _share_dirs(package)]
        if package == "musel_msgs":
            candidates.append(_REPO_MSG_DIR / f"{name}.msg")
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    raise FileNotFoundError(f"no .msg definition for {type_name} (looked in: {', '.join(map(str, candidates))})")


def msg_dependencies(text: str, package: str) -> list[str]:
    """Non-builtin field types of a .msg text as sorted ``pkg/msg/Type`` names (a bare ``Type`` is in ``package``)."""
    deps: set[str] = set()
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        field_type = line.split()[0]  # also for constants ("uint8 NAME=1"): their type is always primitive
        base = re.sub(r"\[.*?\]$", "", field_type)  # arrays: T[], T[3], T[<=3]
        base = base.split("<=", 1)[0]  # bounded strings: string<=10
        if base in _PRIMITIVE_TYPES:
            continue
        if "/" not in base:
            base = f"{package}/{base}"
        deps.add(normalize_type_name(base))
    return sorted(deps)


def full_msgdef(type_name: str, search_dirs: Sequence[Path] | None = None) -> str:
    """The ``ros2msg`` schema text of a type: its .msg text, then each dependency (recursively, once) as
    ``"\\n" + "=" * 80 + "\\nMSG: pkg/msg/Dep\\n" + <Dep.msg text>``, in rosbag2's order."""
    root = normalize_type_name(type_name)
    seen: set[str] = set()

    def append_recursive(name: str, depth: int) -> str:
        if depth > 50:
            raise RecursionError(f"message definition of {root} nests deeper than 50 levels")
        text = find_msg_file(name, search_dirs).read_text(encoding="utf-8")
        result = text
        for dep in msg_dependencies(text, name.split("/")[0]):
            if dep not in seen:
                seen.add(dep)
                result += f"\n{MSG_SEPARATOR}\nMSG: {dep}\n" + append_recursive(dep, depth + 1)
        return result

    return append_recursive(root, 0)


def type_description_hash(type_name: str, search_dirs: Sequence[Path] | None = None) -> str:
    """The RIHS01 type hash from the interface's generated .json next to its .msg, or "" where there is none."""
    name = normalize_type_name(type_name)
    try:
        data = json.loads(find_msg_file(name, search_dirs).with_suffix(".json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return ""
    for entry in data.get("type_hashes", []):
        if entry.get("type_name") == name:
            return str(entry.get("hash_string", ""))
    return ""


def qos_profiles_yaml(**overrides: Any) -> str:
    """``offered_qos_profiles`` channel metadata: a one-profile YAML list as Jazzy's rosbag2 writes it."""
    profile = {**DEFAULT_QOS, **overrides}
    return yaml.safe_dump([profile], sort_keys=False, default_flow_style=False).rstrip("\n")
