"""Start the three nodes as separate processes of this venv and stop them (benchmarks, soak test).

Users start the graph with scripts/start_nodes.sh; this is the same for Python callers that need the PIDs (to
measure memory, say)."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

NODE_EXECUTABLES = ("sim_node", "learner_node", "selector_node")  # console scripts of this venv
STOP_TIMEOUT = 20.0


def start_graph(env: dict, names=NODE_EXECUTABLES) -> dict[str, subprocess.Popen]:
    bin_dir = Path(sys.executable).parent
    return {name: subprocess.Popen([str(bin_dir / name)], env=env, stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL) for name in names}


def stop_graph(processes: dict[str, subprocess.Popen]):
    for process in processes.values():
        process.terminate()
    for process in processes.values():
        try:
            process.wait(timeout=STOP_TIMEOUT)
        except subprocess.TimeoutExpired:
            process.kill()


def rss_mib(pid: int) -> float:
    """Resident memory of a process [MiB] (Linux /proc)."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError(f"no VmRSS for pid {pid}")
