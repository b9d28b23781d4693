"""Configuration dataclasses whose fields carry their own description.

Each setting is declared once, with its default (from the paper where it gives one) and a one-line description;
the nodes turn every field into a ROS parameter with that description, and runs record them all.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
from typing import Any

DOC_KEY = "doc"


def setting(default: Any, doc: str):
    """A dataclass field with a default and a description for ROS parameter descriptors and --help."""
    return dataclasses.field(default=default, metadata={DOC_KEY: doc})


def describe(cls) -> dict[str, str]:
    """Field name -> description of a settings dataclass."""
    return {f.name: f.metadata.get(DOC_KEY, "") for f in dataclasses.fields(cls)}


def to_dict(config) -> dict[str, Any]:
    """Plain dict of a settings dataclass (tuples become lists), for YAML/JSON records."""
    return json.loads(json.dumps(dataclasses.asdict(config)))


def from_dict(cls, values: dict[str, Any]):
    """Build a settings dataclass from a dict (e.g. ROS parameters); unknown names are an error."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(values) - set(fields))
    if unknown:
        raise ValueError(f"unknown {cls.__name__} settings: {unknown}")
    return cls(**{k: tuple(v) if isinstance(v, (list, tuple)) else v for k, v in values.items()})


def settings_hash(config, salt: str = "", exclude: tuple[str, ...] = ()) -> str:
    """Short content hash of a settings dataclass (and a code-version salt): equal inputs give equal results.
    exclude: settings that cannot change this configuration's results (left out, so adding such a setting keeps
    earlier hashes)."""
    values = {name: value for name, value in to_dict(config).items() if name not in exclude}
    text = salt + json.dumps(values, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]
