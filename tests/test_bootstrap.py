"""The bootstrap is idempotent: on a set-up venv a second run only checks, and says so."""
import os
import subprocess
import sys

from conftest import REPO


def test_second_bootstrap_run_only_checks():
    env = dict(os.environ, MUSEL_VENV=sys.prefix)
    result = subprocess.run(["bash", str(REPO / "scripts" / "bootstrap.sh")], env=env, capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stdout + result.stderr
    assert result.stdout.strip().splitlines() == [f"bootstrap: ready ({sys.prefix})"]
