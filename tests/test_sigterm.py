"""Every node ends on its first SIGTERM, within 2 s, whatever it is doing. The stress test starts the graph as
start_nodes.sh does (sim, learner and selector as managed nodes and their lifecycle manager, all together:
scripts/stress/sigterm_stress.py --graph), 30 starts, 3
graphs at a time, each in a domain of its own, and SIGTERMs all of its nodes at once 1 to 10 s after the start
(importing, coming up in order, idle). One survivor fails the test (before the fix, per node: 1
selector in 20 lost its SIGTERM, and 4 learners in 20 took over 2 s to end: torch's teardown). A node whose clean-up
hangs still ends within 2 s."""
import json
import os
import signal
import subprocess
import sys
import time

from conftest import REPO, graph_domain

STARTS = 30
GRAPH = ("sim", "learner", "selector", "manager")


def test_every_node_of_the_graph_ends_on_its_first_sigterm(tmp_path):
    out = tmp_path / "sigterm.json"
    domains = [graph_domain() for _ in range(3)]  # one per parallel graph, this worker's
    result = subprocess.run([sys.executable, str(REPO / "scripts" / "stress" / "sigterm_stress.py"), "--graph",
                             "--starts", str(STARTS), "--parallel", "3", "--earliest", "1", "--latest", "10",
                             "--domains", *domains, "--log-dir", str(tmp_path / "logs"), "--out", str(out)],
                            capture_output=True, text=True, timeout=600)
    assert out.exists(), result.stdout + result.stderr
    results = json.loads(out.read_text())["results"]
    assert result.returncode == 0, result.stdout + result.stderr
    assert len(results) == STARTS * len(GRAPH)
    assert {node: sum(r["node"] == node for r in results) for node in GRAPH} == {node: STARTS for node in GRAPH}
    assert not [r for r in results if r["survived"]], result.stdout
    # 0: rclpy's handler ended it; -15: the SIGTERM came before rclpy.init installed the handler (imports); 1: it
    # was still busy or cleaning up END_WITHIN_S after the signal, and node_support.EndBound ended it
    assert all(r["returncode"] in (0, -15, 1) for r in results if not r["exited_before_sigterm"]), result.stdout
    sigterms = [r["sigterm_after_s"] for r in results]
    assert min(sigterms) < 3 and max(sigterms) > 7  # during the imports and set-up, and well after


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
