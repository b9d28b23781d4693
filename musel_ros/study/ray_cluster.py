"""A study's lockstep groups as Ray tasks (`musel-study run --ray ADDRESS`): one task of one CPU per group, anywhere on
a Ray cluster, or on a local Ray instance (`--ray local`, `workers` CPUs).

A task runs the group exactly as the local path does (`musel-run --group SPEC`, one torch thread) in a temporary
folder on its node, then returns the run folders as one gzipped tar with the group's output; the driver unpacks
them into the study's runs folder. So the cluster needs no shared filesystem, only the project installed the same
way on every node (the same venv, or a runtime_env that builds it). Each node simulates a test grid it has not
cached yet once (minutes; the grids are deterministic, so every node gets the same). docs/STUDIES.md says how to
start a cluster.

Token authentication (ray >= 2.52): `ray start --head` turns it on whenever a token is at hand (RAY_AUTH_TOKEN, the
file RAY_AUTH_TOKEN_PATH names, or ~/.ray/auth_token, which a local `ray.init()` such as `--ray local` writes), but
ray.init does the same only for the address 'auto'; given the head's address, a driver came without the token and
was refused. connect() applies ray start's rule to every address (a driver with a token also works with a cluster
without authentication) and says in one line why a cluster refused it.
"""
from __future__ import annotations

import contextlib
import io
import os
import shutil
import subprocess
import tarfile
import tempfile
import threading
import time
from pathlib import Path
from typing import Sequence

import ray
from ray._private.authentication.authentication_token_setup import (
    AUTH_MODE_ENV_VAR, _enable_token_auth, _get_default_token_path, ensure_token_if_auth_enabled)
from ray._private.authentication.authentication_utils import is_token_auth_enabled
from ray._private.services import canonicalize_bootstrap_address_or_die
from ray._raylet import AuthenticationTokenLoader, GcsClient
from ray.exceptions import AuthenticationError, RpcError

from musel_ros.run.config import RunConfig
from musel_ros.study import StudyError
from musel_ros.study.groups import group_command, group_spec
from musel_ros.study.presets import run_id

LOCAL = "local"
RUNS = "runs"
FORWARDED_ENV = ("MUSEL_CACHE_DIR",)  # to the tasks of a local instance: the driver's test-grid cache
TOKEN_ENV, TOKEN_PATH_ENV = "RAY_AUTH_TOKEN", "RAY_AUTH_TOKEN_PATH"  # ray's token sources, in its order of precedence
TOKEN_HOW = (f"put the head node's token (`ray get-auth-token` there) in {TOKEN_ENV}, in a file named by "
             f"{TOKEN_PATH_ENV}, or in ~/.ray/auth_token")


@ray.remote(num_cpus=1, max_retries=0)
def run_group_task(spec: str, env: dict) -> tuple[int, bytes, str]:
    """On a Ray worker: run the group in a temporary folder; (exit status, runs/ as .tar.gz, the group's output)."""
    with tempfile.TemporaryDirectory(prefix="musel-group-") as tmp:
        spec_path, runs = Path(tmp, "spec.yaml"), Path(tmp, RUNS)
        spec_path.write_text(spec)
        proc = subprocess.run(group_command(spec_path, runs), capture_output=True, text=True,
                              env={**os.environ, **env})
        archive = io.BytesIO()
        with tarfile.open(fileobj=archive, mode="w:gz") as tar:
            if runs.exists():
                tar.add(runs, arcname=RUNS)
        return proc.returncode, archive.getvalue(), proc.stdout + proc.stderr


def connect(address: str) -> None:
    """ray.init on a cluster started apart, with the token `ray start --head` would use here, if there is one.

    One GCS call first: ray.init retries a refused token for 20 s and then says only 'Failed to connect', and an
    unreachable address for minutes."""
    try:
        if AUTH_MODE_ENV_VAR not in os.environ and AuthenticationTokenLoader.instance().has_token(
                ignore_auth_mode=True):
            _enable_token_auth()  # ray start's rule (maybe_enable_token_auth_if_token_available), without its warning
        ensure_token_if_auth_enabled(create_token_if_missing=False)
    except AuthenticationError as exc:  # RAY_AUTH_MODE=token with no token, or RAY_AUTH_TOKEN_PATH unreadable
        raise StudyError(f"no Ray authentication token: {exc.message}; {TOKEN_HOW}") from None
    gcs_address = canonicalize_bootstrap_address_or_die(address)
    try:
        with _stderr_to_devnull():
            GcsClient(address=gcs_address)
    except AuthenticationError:
        raise StudyError(_refusal(address)) from None
    except RpcError as exc:
        raise StudyError(f"cannot reach the Ray cluster at {address!r}: {exc}") from None
    ray.init(address=address, log_to_driver=False)


def _refusal(address: str) -> str:
    """Why the cluster at address refused this driver: no token, token auth turned off here, or a wrong token."""
    mode = os.environ.get(AUTH_MODE_ENV_VAR)
    if is_token_auth_enabled():
        source = TOKEN_ENV if os.environ.get(TOKEN_ENV) else os.environ.get(TOKEN_PATH_ENV) or _get_default_token_path()
        return f"the Ray cluster at {address!r} refused this driver's authentication token (from {source}): {TOKEN_HOW}"
    if mode is not None:
        return (f"the Ray cluster at {address!r} requires an authentication token and {AUTH_MODE_ENV_VAR}={mode} "
                f"turns it off in this driver: unset {AUTH_MODE_ENV_VAR}")
    return f"the Ray cluster at {address!r} requires an authentication token and this driver has none: {TOKEN_HOW}"


@contextlib.contextmanager
def _stderr_to_devnull():
    """Ray's C++ client logs each refused call on file descriptor 2; the CLI reports the refusal once, itself."""
    saved = os.dup(2)
    with open(os.devnull, "w") as devnull:
        os.dup2(devnull.fileno(), 2)
    try:
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


class RayGroups:
    """The study runner's group executor on Ray (the same interface as local_pool.LocalGroups)."""

    def __init__(self, address: str, workers: int, runs_dir: Path, logs_dir: Path, env: dict):
        self.runs_dir, self.logs_dir, self.env = runs_dir, logs_dir, dict(env)
        self._lock, self._stopping, self._refs = threading.Lock(), threading.Event(), {}
        self._started_here = not ray.is_initialized()
        try:
            if address == LOCAL:
                self.env.update({k: os.environ[k] for k in FORWARDED_ENV if k in os.environ})
                if self._started_here:
                    ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
            elif self._started_here:
                connect(address)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise StudyError(f"cannot reach the Ray cluster at {address!r}: {exc}") from None

    def log_path(self, index: int) -> Path:
        return self.logs_dir / f"group-{index}.log"

    def running(self) -> dict:
        """A task's output comes back only when it ends: no progress of running groups (the study's lines then
        count finished runs only)."""
        return {}

    def run(self, index: int, group: Sequence[RunConfig]) -> tuple[int, int | None, float]:
        if self._stopping.is_set():
            return index, None, 0.0
        started = time.monotonic()
        ref = run_group_task.options(name=f"musel-group-{index}").remote(group_spec(group), self.env)
        with self._lock:
            self._refs[index] = ref
        try:
            rc, archive, output = ray.get(ref)
        except ray.exceptions.TaskCancelledError:
            return index, None, 0.0
        except ray.exceptions.RayError as exc:  # the task or its node died: the group failed, the study goes on
            rc, archive, output = 1, b"", f"Ray task failed: {type(exc).__name__}: {exc}"
        finally:
            with self._lock:
                self._refs.pop(index, None)
        self.log_path(index).write_text(output)
        if archive:
            self._unpack(archive, [run_id(c) for c in group])
        return index, rc, time.monotonic() - started

    def _unpack(self, archive: bytes, names: Sequence[str]) -> None:
        """The group's run folders (and nothing else) from the task's archive into the study's runs folder."""
        with tempfile.TemporaryDirectory(dir=self.runs_dir, prefix=".unpack-") as tmp:
            with tarfile.open(fileobj=io.BytesIO(archive), mode="r:gz") as tar:
                tar.extractall(tmp, filter="data")
            for name in names:
                source = Path(tmp, RUNS, name)
                if source.is_dir():
                    shutil.rmtree(self.runs_dir / name, ignore_errors=True)
                    shutil.move(str(source), self.runs_dir / name)

    def stop(self) -> None:
        """Cancel every group (running ones are interrupted; the study reruns them next time)."""
        self._stopping.set()
        with self._lock:
            refs = list(self._refs.values())
        for ref in refs:
            ray.cancel(ref)

    def kill(self) -> None:
        with self._lock:
            refs = list(self._refs.values())
        for ref in refs:
            ray.cancel(ref, force=True)

    def close(self) -> None:
        if self._started_here and ray.is_initialized():
            ray.shutdown()
