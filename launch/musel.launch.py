"""The MUSEL node graph: sim_node, learner_node and selector_node of musel_ros, each given one parameters file, as
managed nodes that lifecycle_manager brings up in that order, as scripts/start_nodes.sh starts them (docs/ROS2.md,
"A launch file"). The graph serves once /musel/graph_state says active (musel-graph wait).

    ros2 launch musel_ros musel.launch.py [task:=one_sphere|two_sphere|box] [params_file:=FILE]

params_file defaults to config/<task>.yaml beside this file's folder: the source tree's config/ when run from a
checkout (launch/musel.launch.py), share/musel_ros/config/ when installed (share/musel_ros/launch/musel.launch.py).
A params_file that is no file stops the launch before any node starts (launch_ros alone would only warn and start
the nodes without it).
"""
import os

from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.actions import OpaqueFunction
from launch.substitutions import LaunchConfiguration
from launch.substitutions import PathJoinSubstitution
from launch.substitutions import ThisLaunchFileDir
from launch_ros.actions import Node

PACKAGE = 'musel_ros'
EXECUTABLES = ('sim_node', 'learner_node', 'selector_node')
NODE_NAMES = ('sim', 'learner', 'selector')  # the nodes EXECUTABLES start (/musel/<name>), in bring-up order
MANAGER = 'lifecycle_manager'


def _require_params_file(context):
    path = LaunchConfiguration('params_file').perform(context)
    if not os.path.isfile(path):
        raise RuntimeError(f'params_file {path} is no file (task:={LaunchConfiguration("task").perform(context)})')
    return []


def generate_launch_description():
    task = LaunchConfiguration('task')
    params_file = LaunchConfiguration('params_file')
    return LaunchDescription([
        DeclareLaunchArgument(
            'task', default_value='one_sphere',
            description='task whose parameters file config/<task>.yaml is the default params_file'),
        DeclareLaunchArgument(
            'params_file',
            # (launch 3.4, Jazzy: PathJoinSubstitution takes no nested list, so '.yaml' is appended outside it)
            default_value=[PathJoinSubstitution([ThisLaunchFileDir(), '..', 'config', task]), '.yaml'],
            description='ROS parameters file passed to every node (--ros-args --params-file)'),
        OpaqueFunction(function=_require_params_file),
        *[Node(package=PACKAGE, executable=executable, parameters=[params_file, {'autostart': False}],
               output='screen') for executable in EXECUTABLES],
        Node(package=PACKAGE, executable=MANAGER, parameters=[{'node_names': list(NODE_NAMES)}], output='screen'),
    ])
