"""The same seed gives the same run: a short default run hashes to the fingerprint committed in the repo.

scripts/fingerprint.py runs it (one sphere, musel, seed 0, 40 iterations, in-process, a 3 x 4 x 4 test grid) in a
fresh process and hashes the test grid's effects, every experience and the RMSE checkpoints bit for bit. A change
that alters any of them (on purpose or not) fails here; regenerate with `scripts/fingerprint.py --write` only for a
change that is meant to alter results, and say so in its commit.
"""
import json
import sys

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts"))
from fingerprint import EXPECTED, fingerprint  # noqa: E402


def test_short_default_run_matches_the_committed_fingerprint():
    assert fingerprint() == json.loads(EXPECTED.read_text())
