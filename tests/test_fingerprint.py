"""The same seed gives the same run: a short default run hashes to the fingerprint committed in the repo, and the
pinned numerics (musel_ros/numerics.py) make that hash independent of the instruction sets the libraries may use.

scripts/fingerprint.py runs it (one sphere, musel, seed 0, 40 iterations, in-process, a 3 x 4 x 4 test grid) in a
fresh process and hashes the test grid's effects, every experience and the RMSE checkpoints bit for bit. A change
that alters any of them (on purpose or not) fails here; regenerate with `scripts/fingerprint.py --write` only for a
change that is meant to alter results, and say so in its commit.
"""
import json
import os
import sys

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts"))
from fingerprint import EXPECTED, fingerprint  # noqa: E402

from musel_ros.numerics import OPT_OUT, PINNED_ENV  # noqa: E402


def test_short_default_run_matches_the_committed_fingerprint():
    assert fingerprint() == json.loads(EXPECTED.read_text())


# What another x86-64 CPU would make each library do, told to it on this one: MKL limited to AVX2 (a CPU without
# AVX-512) or SSE4.2 (one without AVX), OpenBLAS (numpy) on an old core type, oneDNN limited to SSE4.1.
OTHER_CPUS = {"mkl-avx2": {"MKL_ENABLE_INSTRUCTIONS": "AVX2"}, "mkl-sse4_2": {"MKL_ENABLE_INSTRUCTIONS": "SSE4_2"},
              "openblas-prescott": {"OPENBLAS_CORETYPE": "Prescott"}, "onednn-sse41": {"ONEDNN_MAX_CPU_ISA": "SSE41"}}


@pytest.mark.parametrize("cpu", OTHER_CPUS)
def test_pinned_fingerprint_does_not_depend_on_the_instruction_set(cpu):
    assert fingerprint({**os.environ, **OTHER_CPUS[cpu]}) == json.loads(EXPECTED.read_text())


def test_without_the_pins_the_instruction_set_changes_the_run():
    """The counter-check: with the machine's own kernels (opt-out), MKL's AVX2 code path gives another run than its
    SSE2 one (MKL_CBWR); so the pins above are what makes the fingerprint machine-independent."""
    native = {k: v for k, v in os.environ.items() if k not in PINNED_ENV}
    native[OPT_OUT] = "1"
    sse2, avx2 = fingerprint({**native, "MKL_CBWR": "COMPATIBLE"}), fingerprint({**native, "MKL_CBWR": "AVX2"})
    assert sse2["test_grid_effects"] == avx2["test_grid_effects"]  # MKL does not touch the pushes
    assert sse2["experiences"] != avx2["experiences"]
