"""The graph's lease: one run at a time may change the learner's model and the selector's LP state.

Anyone on the DDS domain can call every service, so two `musel-run` against one graph would share (and silently
corrupt) one model. A run therefore acquires the graph with its run id before its first call, and every call that
changes state carries that id. While a run holds the lease, such a call from anyone else is refused with one line
naming the holder and since when. Every call of the holder renews the lease; it lapses `timeout` seconds after the
holder's last call, so a holder that died (SIGKILL) blocks a new run for at most that long, with no cleanup.
On a free graph (never taken, released or lapsed) calls are served and take nothing, except that the last holder's
own call takes its lapsed lease back (a run that was only paused, e.g. SIGSTOP, goes on holding the graph).

This guards against accidents, not attackers: without SROS2 a run id travels in clear (docs/SECURITY.md).
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

DEFAULT_TIMEOUT_S = 10.0   # seconds after the holder's last call; an iteration calls the learner several times a second


class LeaseRefused(RuntimeError):
    """A call from a run that does not hold the graph (the message names the holder)."""


@dataclass(frozen=True)
class Holder:
    run_id: str
    description: str        # who, for the refusal line: e.g. "musel-run 20261214-one_sphere-musel-s0 (pid 123)"
    since: str              # wall-clock time the lease was taken, ISO 8601
    expires: float          # monotonic time it lapses


class GraphLease:
    """The lease of one node (the learner holds the graph's; the selector's stateful calls go through it)."""

    def __init__(self, timeout: float = DEFAULT_TIMEOUT_S, clock: Callable[[], float] = time.monotonic,
                 wall_clock: Callable[[], float] = time.time):
        if not timeout > 0:
            raise ValueError(f"lease timeout must be > 0 s, got {timeout}")
        self.timeout, self._clock, self._wall_clock = timeout, clock, wall_clock
        self._holder: Holder | None = None
        self._lapsed: Holder | None = None   # the last holder, while its lease has lapsed (not released)

    def holder(self) -> Holder | None:
        """The current holder, or None when the graph is free (a lapsed lease is free)."""
        if self._holder is not None and self._clock() >= self._holder.expires:
            self._holder, self._lapsed = None, self._holder
        return self._holder

    def acquire(self, run_id: str, description: str) -> Holder:
        """Take (or renew) the lease for run_id; LeaseRefused while another run holds it."""
        if not run_id:
            raise ValueError("acquiring the graph needs a run id")
        self._admit(run_id)
        return self._take(run_id, description)

    def release(self, run_id: str) -> bool:
        """Give the lease back; True if run_id held it."""
        if self.holder() is not None and self._holder.run_id == run_id:
            self._holder = self._lapsed = None
            return True
        return False

    def admit(self, run_id: str) -> None:
        """Check a state-changing call: LeaseRefused unless run_id holds the graph or the graph is free. The
        holder's call renews the lease; the lapsed holder's call takes it back."""
        self._admit(run_id)
        current = self.holder() or self._lapsed
        if run_id and current is not None and current.run_id == run_id:
            self._take(run_id, current.description)

    def _admit(self, run_id: str) -> None:
        current = self.holder()
        if current is not None and current.run_id != run_id:
            left = current.expires - self._clock()
            raise LeaseRefused(f"the graph is in use by {current.description} since {current.since} (its lease "
                               f"lapses {left:.0f} s after its last call); wait for that run to end")

    def _take(self, run_id: str, description: str) -> Holder:
        current = self.holder() or self._lapsed
        since = current.since if current is not None and current.run_id == run_id else \
            time.strftime("%Y-%m-%dT%H:%M:%S%z", time.localtime(self._wall_clock()))
        self._holder, self._lapsed = Holder(run_id, description, since, self._clock() + self.timeout), None
        return self._holder
