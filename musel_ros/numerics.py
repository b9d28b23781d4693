"""Same seed, same bits across x86-64 CPUs: the numerics settings every process of the project runs under.

Measured (scripts/fingerprint.py under each setting, docs/REPRODUCIBILITY.md): libraries pick kernels by the CPU
they find, and each pick changes the last bits of a run, which a few hundred iterations of active learning turn
into another run (36.60 vs 39.41 mm final RMSE for the same `make run` on two machines):
  - MKL (torch's BLAS/LAPACK) picks AVX-512/AVX2/SSE kernels: MKL_CBWR=AVX2 or COMPATIBLE changed the fingerprint.
    Pinned to COMPATIBLE, the path every x86-64 CPU runs.
  - numpy's own SIMD loops (exp, log, arctan, ...) give other values on other ISAs. Pinned to the baseline.
  - torch's ATen (cpuinfo) and glibc's libm (FMA variants of sin, cos, exp, pow) change runs too, but only on CPUs
    without AVX2 or FMA (pre-2013): ATen's avx2 kernels gave the same bits as its avx512 ones here. They are NOT
    pinned: with either pinned, a resumed run diverged from the uninterrupted one at a push of the same input,
    which exposed that a push's effect can depend on what ran before it in the process; until that is fixed,
    pinning them would trade a rare machine dependence for a certain resume failure (docs/REPRODUCIBILITY.md).
With the pins, the fingerprint stayed the same when MKL was limited to AVX2 or SSE4.2, OpenBLAS set to another core
type or oneDNN limited to SSE4.1 (tests/test_fingerprint.py). Cost: scripts/bench_numerics.py.

The values must be in the environment before MKL and numpy load. In the project's venv, scripts/bootstrap.sh
installs a site hook (`musel_numerics.pth`, written by `write_site_hook`) that puts PINNED_ENV into the
environment of every venv Python process (nodes, musel-run, pytest, scripts) before anything is imported. Outside
the venv, the entry points call `pin_process()`, which re-executes the interpreter once when needed.
MUSEL_NATIVE_NUMERICS=1 opts out (the CPU's own kernels: faster, and machine-dependent results).
"""
from __future__ import annotations

import os
import sys
import sysconfig
from pathlib import Path

PINNED_ENV = {
    "MKL_CBWR": "COMPATIBLE",
    "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR",
}
OPT_OUT = "MUSEL_NATIVE_NUMERICS"
SITE_HOOK = "musel_numerics.pth"  # sorts before ros_wheels_bootstrapper.pth, whose re-exec then carries the pins


def native() -> bool:
    return os.environ.get(OPT_OUT) == "1"


def pinned() -> bool:
    """This process's environment holds every pinned value (or the opt-out)."""
    return native() or all(os.environ.get(k) == v for k, v in PINNED_ENV.items())


def pin_process() -> None:
    """For entry points: unless pinned already, set PINNED_ENV and re-execute this interpreter with it (a value
    read at process start cannot be set later). Never call it from library code."""
    if pinned():
        return
    os.environ.update(PINNED_ENV)
    os.execv(sys.executable, sys.orig_argv)


def record() -> dict:
    """The numerics this run ran under, for its config.yaml."""
    return {"pinned": not native(), **{k: os.environ.get(k, "") for k in (*PINNED_ENV, OPT_OUT)}}


def site_hook_line() -> str:
    """One .pth line: put PINNED_ENV into the environment (keeping values already there) unless opted out."""
    return (f"import os; os.environ.get({OPT_OUT!r}) == '1' or "
            f"[os.environ.setdefault(k, v) for k, v in {PINNED_ENV!r}.items()]\n")


def write_site_hook(site_packages: Path | None = None) -> Path:
    path = Path(site_packages or sysconfig.get_paths()["purelib"]) / SITE_HOOK
    path.write_text(site_hook_line())
    return path


if __name__ == "__main__":  # python -m musel_ros.numerics: install the site hook into this interpreter's venv
    print(write_site_hook())
