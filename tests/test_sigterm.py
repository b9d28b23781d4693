"""Every node ends on its first SIGTERM, within 2 s, whatever it is doing (scripts/stress/sigterm_stress.py): 20 tries per
node, alternately alone (starting, waiting for its task, idle) and busy (a client calling it), the SIGTERM 0.3 to
2.5 s after the start (the learner's imports take about 2). One survivor fails the test: before the fix, 1 selector
in 20 lost its SIGTERM, and 4 learners in 20 took over 2 s to end (torch's teardown)."""
import json
import os
import signal
import subprocess
import sys
import time

from conftest import REPO, graph_domain

TRIES = 20


def test_every_node_ends_on_its_first_sigterm_in_every_try(tmp_path):
    out = tmp_path / "sigterm.json"
    domains = [graph_domain() for _ in range(6)]  # two per node, this worker's
    result = subprocess.run([sys.executable, str(REPO / "scripts" / "stress" / "sigterm_stress.py"), "--tries", str(TRIES),
                             "--latest", "2.5", "--domains", *domains, "--out", str(out)],
                            capture_output=True, text=True, timeout=600)
    report = json.loads(out.read_text())
    assert result.returncode == 0, result.stdout + result.stderr
    results = report["results"]
    assert {node: sum(r["node"] == node for r in results) for node in ("sim", "learner", "selector")} == \
        {"sim": TRIES, "learner": TRIES, "selector": TRIES}
    assert not any(r["survived"] for r in results)
    assert sum(r["busy"] for r in results) == 3 * TRIES // 2  # half of them mid-request
    # 0: rclpy's handler ended it; -15: the SIGTERM came before rclpy.init installed the handler (imports); 1: it
    # was still busy or cleaning up END_WITHIN_S after the signal, and node_support.EndBound ended it
    assert all(r["returncode"] in (0, -15, 1) for r in results if not r["exited_before_sigterm"])


HANGING_NODE = """
import time
from rclpy.node import Node
from musel_ros.ros.node_support import end_process, run_node

class Hanging(Node):
    def __init__(self):
        super().__init__("hanging")
        print("up", flush=True)

    def destroy_node(self):
        time.sleep(10)  # a clean-up that does not end
        super().destroy_node()

end_process(run_node(Hanging))
"""


def test_a_node_whose_clean_up_hangs_still_ends_within_2_s_of_its_sigterm():
    process = subprocess.Popen([sys.executable, "-c", HANGING_NODE], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, env={**os.environ, "ROS_DOMAIN_ID": graph_domain()})
    assert process.stdout.readline().strip() == "up"
    time.sleep(0.5)  # spinning
    sent = time.monotonic()
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=30)
    assert time.monotonic() - sent < 2.0 and process.returncode == 1, err
    assert "in destroy_node" in err  # every thread's stack, in the node's log
