"""Checkpoint files of the effect model, confined to one folder.

Anyone on the DDS domain can call the learner's save/load services, so a request names a file *inside* the
learner's checkpoint_dir: no absolute path, no `..`, no symlink that leads out, no new directories. Every
checkpoint starts with MAGIC, so a save never overwrites a file that is not a checkpoint of this project, and a
load refuses one before torch reads a byte of it.
"""
from __future__ import annotations

from pathlib import Path

MAGIC = b"MUSEL-EFFECT-MODEL-CHECKPOINT\n"


def is_checkpoint(path: Path) -> bool:
    """The file starts with MAGIC."""
    try:
        with open(path, "rb") as f:
            return f.read(len(MAGIC)) == MAGIC
    except OSError:
        return False


def confined(directory: str | Path, name: str) -> Path:
    """The file `name` inside `directory` (created if missing), or ValueError saying why the name is not allowed."""
    if not name:
        raise ValueError("name a checkpoint file inside the learner's checkpoint_dir, got an empty path")
    relative = Path(name)
    if relative.is_absolute() or ".." in relative.parts:
        raise ValueError(f"checkpoint {name!r} must be a file name inside checkpoint_dir {directory} "
                         "(no absolute path, no '..')")
    root = Path(directory).expanduser()
    root.mkdir(parents=True, exist_ok=True)
    root = root.resolve()
    target = (root / relative).resolve()
    if root not in target.parents:
        raise ValueError(f"checkpoint {name!r} leads outside checkpoint_dir {root}")
    if not target.parent.is_dir():
        raise ValueError(f"checkpoint {name!r}: no folder {target.parent.relative_to(root)} in checkpoint_dir {root} "
                         "(the learner creates no folders)")
    return target


def for_saving(directory: str | Path, name: str) -> Path:
    target = confined(directory, name)
    if target.exists() and not (target.is_file() and is_checkpoint(target)):
        raise ValueError(f"{target} exists and is not a MUSEL checkpoint: not overwritten")
    return target


def for_loading(directory: str | Path, name: str) -> Path:
    target = confined(directory, name)
    if not target.is_file():
        raise ValueError(f"no checkpoint {name!r} in checkpoint_dir {target.parent}")
    if not is_checkpoint(target):
        raise ValueError(f"{target} is not a MUSEL checkpoint (it does not start with the checkpoint header)")
    return target


# ------------------------------------------------------------------------------------------------- the file format
FORMAT = 4             # 4: {"format", "family", "config", "effect_scales", "task_space", "model": the family's state}
SVDKL_FORMATS = (2, 3)  # the SVDKL's earlier files: its state at the top level (2: a push task's space), still loaded


def write(path, model) -> None:
    """The model's checkpoint (`encode`) as the file at path."""
    data = encode(model)
    with open(path, "wb") as f:
        f.write(data)


def encode(model) -> bytes:
    """MAGIC, then the model's family, configuration, effect scales, task space and state (torch.save): a
    checkpoint file's bytes, which the learner also hands out over ROS (~/export_model)."""
    import dataclasses
    import io

    import torch

    buffer = io.BytesIO()
    torch.save({"format": FORMAT, "family": model.family, "config": dataclasses.asdict(model.config),
                "effect_scales": {"scale": model.scales.scale.tolist(), "noise_std": model.scales.noise_std.tolist(),
                                  "source": list(model.scales.source)},
                "task_space": model.task_space.description(), "model": model.state()}, buffer)
    return MAGIC + buffer.getvalue()


def read(path) -> dict:
    """The checkpoint's contents in format 4's layout; ValueError for a file that is not one of our checkpoints
    (checked before torch reads it), a damaged or truncated one or one of an unknown format."""
    with open(path, "rb") as f:
        return decode(f.read(), str(path))


def decode(data: bytes, source: str = "checkpoint") -> dict:
    """`read` of a checkpoint's bytes; `source` names them in the errors."""
    import io

    import torch

    if not data.startswith(MAGIC):
        raise ValueError(f"{source}: not an effect-model checkpoint (no checkpoint header)")
    try:
        state = torch.load(io.BytesIO(data[len(MAGIC):]), weights_only=True)
    except Exception as exc:  # noqa: BLE001: torch's unpickler raises many types on a damaged file
        first = (str(exc).splitlines() or [""])[0]
        raise ValueError(f"{source}: a damaged or truncated checkpoint ({type(exc).__name__}: {first})") from None
    if not isinstance(state, dict) or state.get("format") not in (FORMAT, *SVDKL_FORMATS):
        found = state.get("format") if isinstance(state, dict) else None
        raise ValueError(f"{source}: a checkpoint of format {found}, this version reads {FORMAT} (and the SVDKL's "
                         f"{', '.join(map(str, SVDKL_FORMATS))})")
    if state["format"] in SVDKL_FORMATS:
        state = {**state, "family": "svdkl", "model": state}
    return state
