"""The same seed gives the same run: a short default run hashes to the fingerprint committed in the repo, and the
pinned numerics (musel_ros/numerics.py, musel_ros/model/elementwise.py) make that hash independent of the CPU.

scripts/checks/fingerprint.py runs it (one sphere, musel, seed 0, 40 iterations, in-process, a 3 x 4 x 4 test grid) in a
fresh process and hashes the test grid's effects, every experience and the RMSE checkpoints bit for bit. A change
that alters any of them (on purpose or not) fails here; regenerate with `scripts/checks/fingerprint.py --write` only for a
change that is meant to alter results, and say so in its commit. The fingerprint holds on the platform it names
(x86-64 Linux with Debian 12's glibc, docs/REPRODUCIBILITY.md); elsewhere these tests say so and skip.
"""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import REPO

sys.path.insert(0, str(REPO / "scripts" / "checks"))
from fingerprint import EXPECTED, fingerprint, platform_tag  # noqa: E402

from musel_ros.numerics import OPT_OUT, PINNED_ENV  # noqa: E402

NATIVE_SHIMS = REPO / "tests" / "native"
COMMITTED = json.loads(EXPECTED.read_text())

pytestmark = pytest.mark.skipif(platform_tag() != COMMITTED["platform"],
                                reason=f"the fingerprint is of {COMMITTED['platform']}, this is {platform_tag()}")


def expected() -> dict:
    """The run's hashes (tests/test_push_memory.py checks the ordered pushes')."""
    return {k: v for k, v in COMMITTED.items() if k not in ("platform", "ordered_pushes")}


@pytest.fixture(scope="module")
def shims(tmp_path_factory) -> dict[str, Path]:
    """tests/native/*.c built into LD_PRELOAD libraries (the bootstrap needs a C compiler anyway)."""
    compiler = shutil.which("cc") or shutil.which("gcc")
    if compiler is None:
        pytest.skip("no C compiler for the LD_PRELOAD shims")
    out = tmp_path_factory.mktemp("shims")
    built = {}
    for source in NATIVE_SHIMS.glob("*.c"):
        built[source.stem] = out / f"lib{source.stem}.so"
        subprocess.run([compiler, "-shared", "-fPIC", "-O2", "-o", str(built[source.stem]), str(source), "-ldl"],
                       check=True)
    return built


def test_short_default_run_matches_the_committed_fingerprint():
    assert fingerprint() == expected()


def other_cpu(name: str, shims: dict[str, Path], vml_calls: Path) -> dict[str, str]:
    """What another x86-64 CPU would make each library do, told to it on this one (VML's calls counted):
    - intel-avx2: an Intel CPU without AVX-512 (MKL told it runs on an Intel CPU and limited to AVX2);
    - older-isa: an older CPU's libraries (MKL limited to SSE4.2, OpenBLAS (numpy) on an old core type, oneDNN
      limited to SSE4.1, glibc's libm without SSE4; ATen keeps its pin, whose kernels are named by the platform)."""
    count_vml = {"LD_PRELOAD": str(shims["vml_calls"]), "VML_CALLS_OUT": str(vml_calls)}
    if name == "intel-avx2":
        return {**count_vml, "LD_PRELOAD": f"{shims['mkl_intel_cpu']} {shims['vml_calls']}",
                "MKL_ENABLE_INSTRUCTIONS": "AVX2"}
    return {**count_vml, "MKL_ENABLE_INSTRUCTIONS": "SSE4_2",
            "OPENBLAS_CORETYPE": "Prescott", "ONEDNN_MAX_CPU_ISA": "SSE41",
            "GLIBC_TUNABLES": PINNED_ENV["GLIBC_TUNABLES"] + ",-SSE4_1,-SSE4_2"}


@pytest.mark.parametrize("cpu", ["intel-avx2", "older-isa"])
def test_pinned_fingerprint_does_not_depend_on_the_cpu(cpu, shims, tmp_path):
    """MKL takes other branches on Intel CPUs than on others (under MKL_CBWR=COMPATIBLE: 'SSE2 enabled processors'
    against 'Architecture processors' in MKL_VERBOSE); MKL's vector math (VML: torch's exp, log, sqrt of float
    tensors) picks kernels by the CPU and is not IEEE-exact, so the run must never call it (it goes through
    musel_ros.model.elementwise). The VML counter is checked to count first."""
    vml_calls = tmp_path / "vml_calls.txt"
    env = {**os.environ, **other_cpu(cpu, shims, vml_calls)}
    subprocess.run([sys.executable, "-c", "import torch; torch.ones(100).exp(); torch.ones(100).log()"], env=env,
                   check=True)
    assert vml_calls.read_text().split() == ["vmsExp", "1", "vmsLn", "1"]
    vml_calls.unlink()
    assert fingerprint(env) == expected()
    assert not vml_calls.exists() or vml_calls.read_text() == ""


def test_without_the_pins_the_instruction_set_changes_the_run():
    """The counter-check: with the machine's own kernels (opt-out), MKL's AVX2 code path gives another run than its
    SSE2 one (MKL_CBWR); so the pins above are what makes the fingerprint machine-independent."""
    native = {k: v for k, v in os.environ.items() if k not in PINNED_ENV}
    native[OPT_OUT] = "1"
    sse2, avx2 = fingerprint({**native, "MKL_CBWR": "COMPATIBLE"}), fingerprint({**native, "MKL_CBWR": "AVX2"})
    assert sse2["test_grid_effects"] == avx2["test_grid_effects"]  # MKL does not touch the pushes
    assert sse2["experiences"] != avx2["experiences"]


@pytest.mark.skipif(PINNED_ENV["ATEN_CPU_CAPABILITY"] != "avx2", reason="ATen's avx2 kernels are not pinned here")
def test_atens_baseline_kernels_give_another_run():
    """Why ATen is pinned, and why the fingerprint names its kernels: its baseline kernels (a CPU without AVX2 and
    FMA) give another run than its AVX2 ones, which every AVX2 CPU (AVX-512 ones included) runs under the pin."""
    assert fingerprint({**os.environ, "ATEN_CPU_CAPABILITY": "default"})["experiences"] != expected()["experiences"]
