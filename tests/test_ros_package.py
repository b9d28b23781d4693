"""The ROS 2 side of the package: the committed parameter files (config/*.yaml) are accepted by every node, a
misspelt key stops a node, and a colcon workspace builds musel_msgs and musel_ros so that `ros2 run`'s lookup (the
ament index, lib/musel_ros/<executable>) finds a sim node that serves."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from conftest import REPO, VENV_BIN, graph_domain
from musel_ros import names

CONFIGS = sorted((REPO / "config").glob("*.yaml"))
NODE_SECTIONS = {names.node_path(names.SIM_NODE): "sim_node.node:SimNode",
                 names.node_path(names.LEARNER_NODE): "learner_node.node:LearnerNode",
                 names.node_path(names.SELECTOR_NODE): "selector_node.node:SelectorNode",
                 names.node_path(names.EXPERIMENT_NODE): "experiment_node.node:ExperimentNode"}


def node_with_params_file(path: Path, section: str):
    """The node of a params-file section, built in a context of its own with `--ros-args --params-file path`:
    {parameter: value} it ended up with (raises what the node raises)."""
    import importlib

    import rclpy

    module, cls = NODE_SECTIONS[section].split(":")
    context = rclpy.context.Context()
    rclpy.init(context=context, args=["--ros-args", "--params-file", str(path)])
    try:
        node = getattr(importlib.import_module(module), cls)(context=context)
        try:
            return {name: node.get_parameter(name).value for name in node._parameters}
        finally:
            node.destroy_node()
    finally:
        rclpy.shutdown(context=context)


def test_there_is_a_parameter_file_per_task():
    from musel_ros.world.config import TASKS
    assert [p.stem for p in CONFIGS] == sorted(TASKS)


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_every_node_accepts_each_parameter_file_and_takes_its_values(path):
    sections = yaml.safe_load(path.read_text())
    assert set(sections) == set(NODE_SECTIONS)
    for section, content in sections.items():
        taken = node_with_params_file(path, section)
        for key, value in content["ros__parameters"].items():
            assert list(taken[key]) == value if isinstance(value, list) else taken[key] == value, (section, key)


def test_a_misspelt_key_in_a_parameter_file_stops_the_node(tmp_path):
    content = yaml.safe_load(CONFIGS[0].read_text())
    content[names.node_path(names.LEARNER_NODE)]["ros__parameters"]["n_inducng"] = 20
    path = tmp_path / "typo.yaml"
    path.write_text(yaml.safe_dump(content))
    with pytest.raises(ValueError, match="unknown parameter.*n_inducng"):
        node_with_params_file(path, names.node_path(names.LEARNER_NODE))


def test_a_colcon_workspace_builds_musel_ros_and_ros2_run_finds_the_sim_node(tmp_path):
    """colcon (the venv's) builds musel_ros from a copy of this repository over the venv as its underlay (which holds
    musel_msgs: scripts/bootstrap.sh builds that package with the same colcon on every machine, so it is not built
    a second time here, two minutes of the suite); with that install's environment the ament index lists musel_ros
    and lib/musel_ros/sim_node starts a node that serves push."""
    source = tmp_path / "ws" / "src" / "musel_ros"
    files = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=REPO,
                           capture_output=True, text=True, check=True).stdout.split()
    for name in files:
        if (REPO / name).is_file():
            (source / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / name, source / name)
    ws, venv = tmp_path / "ws", Path(sys.prefix)
    env = {**os.environ, "AMENT_PREFIX_PATH": str(venv), "CMAKE_PREFIX_PATH": str(venv),
           "PATH": f"{VENV_BIN}:{os.environ['PATH']}"}
    build = subprocess.run([str(VENV_BIN / "colcon"), "build", "--base-paths", str(source)],
                           cwd=ws, env=env, capture_output=True, text=True, timeout=600)
    assert build.returncode == 0, build.stdout[-3000:] + build.stderr[-3000:]
    install = ws / "install"
    assert (install / "musel_ros" / "lib" / "musel_ros" / "sim_node").exists()
    assert (install / "musel_ros" / "share" / "musel_ros" / "config" / "one_sphere.yaml").exists()
    site = f"lib/python{sys.version_info.major}.{sys.version_info.minor}/site-packages"
    assert not (install / "musel_msgs").exists(), "musel_msgs comes from the underlay"
    run_env = {**env, "AMENT_PREFIX_PATH": f"{install / 'musel_ros'}:{venv}", "PYTHONPATH": str(install / "musel_ros" / site)}
    lookup = subprocess.run([sys.executable, "-c", "from ament_index_python.packages import get_package_prefix, "
                             "get_packages_with_prefixes as p; print('musel_ros' in p(), get_package_prefix('musel_ros'))"],
                            env=run_env, capture_output=True, text=True, check=True)
    assert lookup.stdout.split() == ["True", str(install / "musel_ros")]
    # scripts/start_nodes.sh takes its executables from that install now (no ros2 CLI here: the ament index path).
    resolved = subprocess.run([sys.executable, "-m", "musel_ros.ros.executables", "learner_node"], env=run_env,
                              capture_output=True, text=True, check=True)
    assert resolved.stdout.split() == [str(install / "musel_ros" / "lib" / "musel_ros" / "learner_node")]
    assert "from the ament index" in resolved.stderr
    domain = graph_domain()
    node_env = {**run_env, "ROS_DOMAIN_ID": domain, "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    node = subprocess.Popen([str(install / "musel_ros" / "lib" / "musel_ros" / "sim_node")], env=node_env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        ready = subprocess.run([sys.executable, "-m", "musel_ros.ros.wait_for_services", "--timeout", "60",
                                names.PUSH_SERVICE], env=node_env, capture_output=True, text=True)
        assert ready.returncode == 0, ready.stderr
    finally:
        node.terminate()
        node.wait(timeout=30)
