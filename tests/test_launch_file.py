"""launch/musel.launch.py without launch installed (launch and launch_ros are no wheels here): it compiles, starts the
executables scripts/start_nodes.sh starts by default, each of them a console script of this project, with a
parameters file that exists for its default task; setup.py installs it to share/musel_ros/launch, where `ros2 launch
musel_ros musel.launch.py` looks; the nodes it starts are the ones its lifecycle manager brings up. Where launch_ros
is importable, its Node commands are evaluated too."""
import ast
import os
import re
import runpy
import tomllib
from pathlib import Path
from unittest import mock

import pytest

from conftest import REPO

LAUNCH_FILE = REPO / "launch" / "musel.launch.py"


def constant(tree: ast.Module, name: str):
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == name for t in node.targets):
            return ast.literal_eval(node.value)
    raise AssertionError(f"{name} is not assigned at the top of {LAUNCH_FILE}")


def declared_defaults(tree: ast.Module) -> dict:
    """{argument: its literal default, or the default's AST} of every DeclareLaunchArgument('name', ...)."""
    found = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "DeclareLaunchArgument":
            default = next((k.value for k in node.keywords if k.arg == "default_value"), None)
            found[ast.literal_eval(node.args[0])] = ast.literal_eval(default) if isinstance(default, ast.Constant) \
                else default
    return found


def test_the_launch_file_starts_start_nodes_default_graph_of_console_scripts():
    tree = ast.parse(LAUNCH_FILE.read_text(), str(LAUNCH_FILE))
    compile(tree, str(LAUNCH_FILE), "exec")
    scripts = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]["scripts"]
    executables = constant(tree, "EXECUTABLES")
    assert constant(tree, "PACKAGE") == "musel_ros" and set(executables) <= set(scripts)
    default_only = re.search(r'only="([a-z,]+)"', (REPO / "scripts" / "start_nodes.sh").read_text()).group(1)
    assert list(executables) == [f"{name}_node" for name in default_only.split(",")]
    assert list(constant(tree, "NODE_NAMES")) == default_only.split(",")  # the manager's bring-up order
    assert constant(tree, "MANAGER") in scripts


def test_its_default_task_has_a_parameters_file():
    defaults = declared_defaults(ast.parse(LAUNCH_FILE.read_text()))
    assert set(defaults) == {"task", "params_file"}
    assert (REPO / "config" / f"{defaults['task']}.yaml").is_file()


def test_setup_installs_it_to_share_beside_the_parameter_files():
    with mock.patch("setuptools.setup") as setup:
        cwd = os.getcwd()
        os.chdir(REPO)
        try:
            runpy.run_path(str(REPO / "setup.py"), run_name="__main__")
        finally:
            os.chdir(cwd)
    data_files = dict(setup.call_args.kwargs["data_files"])
    assert data_files["share/musel_ros/launch"] == ["launch/musel.launch.py"]
    assert "config/one_sphere.yaml" in data_files["share/musel_ros/config"]  # ../config from the launch folder


def test_launch_ros_evaluates_its_node_commands():
    pytest.importorskip("launch_ros", reason="launch_ros is not installed (no ros2 launch here)")
    from launch import LaunchContext
    from launch.actions import DeclareLaunchArgument
    from launch.launch_description_sources import PythonLaunchDescriptionSource
    from launch.utilities import perform_substitutions
    from launch_ros.actions import Node

    description = PythonLaunchDescriptionSource(str(LAUNCH_FILE)).get_launch_description(LaunchContext())
    context = LaunchContext()
    context.extend_locals({"current_launch_file_directory": str(LAUNCH_FILE.parent)})
    for entity in description.entities:
        if isinstance(entity, DeclareLaunchArgument):
            entity.visit(context)
    params_file = Path(context.launch_configurations["params_file"])
    assert params_file.resolve() == (REPO / "config" / "one_sphere.yaml").resolve()
    nodes = [e for e in description.entities if isinstance(e, Node)]
    assert [n.node_executable for n in nodes] == ["sim_node", "learner_node", "selector_node", "lifecycle_manager"]
    for node in nodes:  # found through the ament index: lib/musel_ros/<executable>
        node._perform_substitutions(context)
        command = [perform_substitutions(context, part) for part in node.cmd if "ros_specific" not in str(part)]
        assert command[0].endswith(f"lib/musel_ros/{node.node_executable}")
        if node.node_executable != "lifecycle_manager":
            assert command[command.index("--params-file") + 1] == str(params_file)
