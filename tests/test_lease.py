"""The graph lease (musel_ros.lease): one run at a time, renewed by its calls, lapsing after the holder's last call."""
import pytest

from musel_ros.lease import GraphLease, LeaseRefused


class Clock:
    """A clock the test advances by hand (seconds)."""

    def __init__(self):
        self.now = 1000.0

    def __call__(self):
        return self.now


@pytest.fixture
def clock():
    return Clock()


@pytest.fixture
def lease(clock):
    return GraphLease(timeout=10.0, clock=clock, wall_clock=lambda: 0.0)


def test_a_held_graph_refuses_every_other_caller_with_the_holder_and_since(lease):
    lease.acquire("run-a", "musel-run A (pid 1)")
    for caller in ("run-b", ""):
        with pytest.raises(LeaseRefused, match=r"in use by musel-run A \(pid 1\) since 1970-01-01"):
            lease.admit(caller)
    with pytest.raises(LeaseRefused, match="musel-run A"):
        lease.acquire("run-b", "musel-run B")
    lease.admit("run-a")  # the holder's own calls pass
    assert lease.holder().run_id == "run-a"


def test_the_holders_calls_renew_the_lease_and_it_lapses_timeout_after_the_last(lease, clock):
    lease.acquire("run-a", "A")
    for _ in range(5):  # 5 x 8 s = 40 s, longer than the timeout, but never 10 s without a call
        clock.now += 8.0
        lease.admit("run-a")
    clock.now += 9.9
    with pytest.raises(LeaseRefused, match="lapses 0 s after its last call"):
        lease.admit("run-b")
    clock.now += 0.1  # 10 s after the last call: a SIGKILLed holder blocks no longer than this
    assert lease.holder() is None
    assert lease.acquire("run-b", "B").run_id == "run-b"


def test_a_free_graph_serves_anyone_and_only_the_lapsed_holder_takes_it_back(lease, clock):
    lease.admit("")  # a tool without a run, or with any id: served, takes nothing
    lease.admit("some-tool")
    assert lease.holder() is None
    lease.acquire("run-a", "A")
    clock.now += 60  # run-a was paused (SIGSTOP) far past its lease
    lease.admit("someone-else")
    assert lease.holder() is None
    lease.admit("run-a")  # its next call takes its own lease back, with its old since
    assert lease.holder().run_id == "run-a"
    with pytest.raises(LeaseRefused):
        lease.admit("")


def test_release_only_by_the_holder_and_since_is_kept_on_renewal(lease, clock):
    first = lease.acquire("run-a", "A")
    clock.now += 5
    assert lease.acquire("run-a", "A").since == first.since
    assert not lease.release("run-b") and lease.holder() is not None
    assert lease.release("run-a") and lease.holder() is None
    with pytest.raises(ValueError, match="needs a run id"):
        lease.acquire("", "nobody")
    with pytest.raises(ValueError, match="timeout"):
        GraphLease(timeout=0)
