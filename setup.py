"""The ament_python side of the package, for colcon in a ROS 2 workspace (docs/ROS2.md). The metadata, packages and
executables live in pyproject.toml; this adds what a ROS 2 install needs beside them: the ament index marker,
package.xml, the parameter files, the launch file and the docs under share/musel_ros/."""
from glob import glob

from setuptools import setup

PACKAGE = "musel_ros"

setup(data_files=[
    ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
    (f"share/{PACKAGE}", ["package.xml"]),
    (f"share/{PACKAGE}/config", sorted(glob("config/*.yaml"))),
    (f"share/{PACKAGE}/launch", sorted(glob("launch/*.launch.py"))),
    (f"share/{PACKAGE}/docs", sorted(glob("docs/*.md"))),
])
