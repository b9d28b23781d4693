"""Same seed, same bits on any x86-64-v3 CPU (AVX2 and FMA): the numerics settings every process of the project
runs under.

Libraries pick kernels by the CPU they find, and each pick changes the last bits of a run, which a few hundred
iterations of active learning turn into another run (docs/REPRODUCIBILITY.md has the measurements):
  - MKL (torch's BLAS/LAPACK) picks AVX-512/AVX2/SSE kernels. Pinned to its COMPATIBLE branch (MKL_CBWR).
  - numpy's own SIMD loops (exp, log, arctan, ...) give other values on other ISAs. Pinned to the baseline.
  - torch's ATen picks AVX-512, AVX2 or baseline kernels (cpuinfo). Pinned to AVX2 on CPUs that have AVX2 and FMA
    (an AVX-512 CPU runs the same code as an AVX2 one), to the baseline elsewhere. The baseline kernels give
    another run (tests/test_fingerprint.py), so a CPU without AVX2 has bits of its own; pinning the baseline
    everywhere would cost 1.5x a lockstep training round.
  - glibc's libm (numpy's float64 sin/cos, torch's baseline exp, pybullet) picks FMA/AVX2 variants (ifunc).
    Pinned to the baseline variants by hiding AVX, AVX2, FMA and FMA4 from glibc (GLIBC_TUNABLES).
  - MKL's vector math (VML: torch's exp, log and sqrt of float tensors) ignores all of these and is not IEEE-exact:
    it is kept off the seeded path instead (musel_ros.model.elementwise).
With them, the fingerprint (tests/test_fingerprint.py) is the same on an AMD EPYC, with MKL told it runs on an
Intel CPU, with each library told another instruction set, and under QEMU emulating an Intel and an AMD CPU. Cost:
scripts/bench/bench_numerics.py.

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
from pathlib import Path

ATEN_FEATURES = {"avx2", "fma"}  # what ATen's avx2 kernels need (/proc/cpuinfo flags)


def aten_capability() -> str:
    """ATen's kernels for this CPU: its AVX2 ones where it has AVX2 and FMA, its baseline ones elsewhere."""
    try:
        flags = next((line.split(":", 1)[1].split() for line in Path("/proc/cpuinfo").read_text().splitlines()
                      if line.startswith("flags")), [])
    except OSError:
        flags = []
    return "avx2" if ATEN_FEATURES <= set(flags) else "default"


PINNED_ENV = {
    "MKL_CBWR": "COMPATIBLE",
    "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR",
    "ATEN_CPU_CAPABILITY": aten_capability(),
    "GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4",
}
READ_AT_EXEC = ("GLIBC_TUNABLES",)  # read by the dynamic loader before any Python runs: must be there at exec
OPT_OUT = "MUSEL_NATIVE_NUMERICS"
SITE_HOOK = "musel_numerics.pth"  # sorts before ros_wheels_bootstrapper.pth, whose re-exec then carries the pins


def native() -> bool:
    return os.environ.get(OPT_OUT) == "1"


def pinned() -> bool:
    """Every pinned variable is in this process's environment (the pinned value, or one set on purpose, which
    record() then shows) or the opt-out is; those of READ_AT_EXEC were there, the same, when it started."""
    if native():
        return True
    at_exec = _environment_at_exec()
    return all(k in os.environ and (k not in READ_AT_EXEC or at_exec.get(k) == os.environ[k]) for k in PINNED_ENV)


def _environment_at_exec() -> dict[str, str]:
    """The environment this process was started with (Linux: /proc/self/environ), not the one it has now."""
    try:
        raw = Path("/proc/self/environ").read_bytes()
    except OSError:
        return dict(os.environ)
    pairs = (entry.split(b"=", 1) for entry in raw.split(b"\0") if b"=" in entry)
    return {k.decode(errors="replace"): v.decode(errors="replace") for k, v in pairs}


def pin_process() -> None:
    """For entry points: unless pinned already, put PINNED_ENV into the environment as the site hook does and
    re-execute this interpreter with it (a value read at process start cannot be set later). Never call it from
    library code."""
    if pinned():
        return
    put_pins_in_environment()
    os.execv(sys.executable, sys.orig_argv)


def record() -> dict:
    """The numerics this run ran under, for its config.yaml (pinned: exactly PINNED_ENV)."""
    exact = not native() and all(os.environ.get(k) == v for k, v in PINNED_ENV.items())
    return {"pinned": exact, **{k: os.environ.get(k, "") for k in (*PINNED_ENV, OPT_OUT)}}


def put_pins_in_environment() -> None:
    """PINNED_ENV into os.environ, keeping values already there (the site hook's work)."""
    for key, value in PINNED_ENV.items():
        os.environ.setdefault(key, value)


def site_hook_line() -> str:
    """One .pth line: put PINNED_ENV into the environment (keeping values already there) unless opted out. It
    imports this module (light: the standard library only) so that ATen's pin is this CPU's, and does nothing
    where the project is not importable (a venv whose checkout moved)."""
    return (f"import os, importlib.util; os.environ.get({OPT_OUT!r}) == '1' or "
            f"importlib.util.find_spec('musel_ros') is None or "
            f"__import__('musel_ros.numerics', fromlist=['numerics']).put_pins_in_environment()\n")


def write_site_hook(site_packages: Path | None = None) -> Path:
    import sysconfig  # here, not at the top: every venv process imports this module through the site hook

    path = Path(site_packages or sysconfig.get_paths()["purelib"]) / SITE_HOOK
    path.write_text(site_hook_line())
    return path
