"""Same seed, same bits on any x86-64 CPU: the numerics settings every process of the project runs under.

Libraries pick kernels by the CPU they find, and each pick changes the last bits of a run, which a few hundred
iterations of active learning turn into another run (docs/REPRODUCIBILITY.md has the measurements):
  - MKL (torch's BLAS/LAPACK) picks AVX-512/AVX2/SSE kernels. Pinned to its COMPATIBLE branch (MKL_CBWR).
  - numpy's own SIMD loops (exp, log, arctan, ...) give other values on other ISAs. Pinned to the baseline.
  - torch's ATen picks AVX-512, AVX2 or baseline kernels (cpuinfo). Pinned to the baseline ("default").
  - glibc's libm (numpy's float64 sin/cos, torch's baseline exp, pybullet) picks FMA/AVX2 variants (ifunc).
    Pinned to the baseline variants by hiding AVX, AVX2, FMA and FMA4 from glibc (GLIBC_TUNABLES).
  - MKL's vector math (VML: torch's exp, log and sqrt of float tensors) ignores all of these and is not IEEE-exact:
    it is kept off the seeded path instead (musel_ros.model.elementwise).
With them, the fingerprint (tests/test_fingerprint.py) is the same on an AMD EPYC, with MKL told it runs on an
Intel CPU, with each library told another instruction set, and under QEMU emulating an Intel and an AMD CPU. Cost:
scripts/bench_numerics.py.

The values must be in the environment before the libraries load, GLIBC_TUNABLES before the process starts (the
dynamic loader reads it). In the project's venv, scripts/bootstrap.sh installs a site hook (`musel_numerics.pth`,
written by `write_site_hook`) that puts PINNED_ENV into the environment of every venv Python process before
anything is imported; ros-wheels-bootstrapper's re-exec of the interpreter, right after it, starts the process anew
with them. Outside the venv, the entry points call `pin_process()`, which re-executes the interpreter once when
needed. MUSEL_NATIVE_NUMERICS=1 opts out (the CPU's own kernels: faster, and machine-dependent results).
"""
from __future__ import annotations

import os
import sys
import sysconfig
from pathlib import Path

PINNED_ENV = {
    "MKL_CBWR": "COMPATIBLE",
    "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR",
    "ATEN_CPU_CAPABILITY": "default",
    "GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4",
}
READ_AT_EXEC = ("GLIBC_TUNABLES",)  # read by the dynamic loader before any Python runs: must be there at exec
OPT_OUT = "MUSEL_NATIVE_NUMERICS"
SITE_HOOK = "musel_numerics.pth"  # sorts before ros_wheels_bootstrapper.pth, whose re-exec then carries the pins


def native() -> bool:
    return os.environ.get(OPT_OUT) == "1"


def pinned() -> bool:
    """This process's environment holds every pinned value (or the opt-out), and those of READ_AT_EXEC were there
    when the process started."""
    if native():
        return True
    at_exec = _environment_at_exec()
    return all(os.environ.get(k) == v and (k not in READ_AT_EXEC or at_exec.get(k) == v)
               for k, v in PINNED_ENV.items())


def _environment_at_exec() -> dict[str, str]:
    """The environment this process was started with (Linux: /proc/self/environ), not the one it has now."""
    try:
        raw = Path("/proc/self/environ").read_bytes()
    except OSError:
        return dict(os.environ)
    pairs = (entry.split(b"=", 1) for entry in raw.split(b"\0") if b"=" in entry)
    return {k.decode(errors="replace"): v.decode(errors="replace") for k, v in pairs}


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
