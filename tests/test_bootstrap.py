"""The bootstrap is idempotent: on a set-up venv a second run only checks, and says so."""
import os
import signal
import subprocess
import sys

from conftest import REPO

CHECK_TIMEOUT_S = 120


def test_second_bootstrap_run_only_checks():
    env = dict(os.environ, MUSEL_VENV=sys.prefix)
    # In a session of its own: a bootstrap that does work (the venv was not set up for this tree) and overruns is
    # ended with everything it started (pip, colcon), which would otherwise go on writing into the venv.
    process = subprocess.Popen(["bash", str(REPO / "scripts" / "bootstrap.sh")], env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        out, err = process.communicate(timeout=CHECK_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        out, err = process.communicate()
        raise AssertionError(f"the bootstrap did more than check for {CHECK_TIMEOUT_S} s (run `make setup`):\n{out}")
    assert process.returncode == 0, out + err
    assert out.strip().splitlines() == [f"bootstrap: ready ({sys.prefix})"]
