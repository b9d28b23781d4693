"""Where a node's executable comes from, decided in one place for scripts/start_nodes.sh: `ros2 run musel_ros
<name>` when a ros2 CLI is on PATH and the ament index knows musel_ros (a sourced colcon install), else the same
lookup `ros2 run` does, through ament_index_python (<prefix>/lib/musel_ros/<name>), else this venv's entry point.

    python -m musel_ros.ros.executables NAME     -> the command, one word per line; stderr: which source
"""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

from ament_index_python.packages import PackageNotFoundError, get_package_prefix

PACKAGE = "musel_ros"


def resolve(name: str) -> tuple[list[str], str]:
    """(command, where it came from) of executable `name` of this package."""
    try:
        prefix = Path(get_package_prefix(PACKAGE))
    except (PackageNotFoundError, OSError):  # OSError: no AMENT_PREFIX_PATH at all (no ROS environment sourced)
        prefix = None
    if prefix is not None and (prefix / "lib" / PACKAGE / name).exists():
        if shutil.which("ros2"):
            return ["ros2", "run", PACKAGE, name], f"ros2 run ({prefix})"
        return [str(prefix / "lib" / PACKAGE / name)], f"the ament index ({prefix})"
    return [str(Path(sys.executable).parent / name)], f"the venv ({Path(sys.executable).parent})"


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m musel_ros.ros.executables NAME", file=sys.stderr)
        return 2
    command, source = resolve(args[0])
    print("\n".join(command))
    print(f"{args[0]}: from {source}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
