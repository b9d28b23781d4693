"""A short soak in CI (scripts/stress/soak.py runs the long one): no failed valid call, bounded node memory."""
import json
import os
import subprocess
import sys

from conftest import REPO, graph_domain


def test_short_soak_has_no_failed_call_and_bounded_memory(tmp_path):
    out = tmp_path / "soak.json"
    env = dict(os.environ, ROS_DOMAIN_ID=graph_domain())
    result = subprocess.run([sys.executable, str(REPO / "scripts" / "stress" / "soak.py"), "--pushes", "150",
                             "--predicts", "600", "--out", str(out)], capture_output=True, text=True, timeout=300,
                            env=env)
    report = json.loads(out.read_text())
    assert result.returncode == 0, result.stdout + result.stderr
    assert report["failed_calls"] == 0 and report["calls"] == {"push": 150, "predict": 600}
    assert max(report["rss_growth_mib"].values()) <= report["max_growth_mib"]
