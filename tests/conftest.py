"""Test isolation: a ROS domain of our own on loopback, and a private cache directory for test grids."""
import os
import sys
from pathlib import Path

import pytest

# Before rclpy loads: a session-unique domain (0..101 are valid for FastDDS on one host) and loopback discovery,
# so concurrent test sessions and other graphs on this machine never see each other.
os.environ.setdefault("ROS_DOMAIN_ID", str(1 + os.getpid() % 100))
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"

REPO = Path(__file__).resolve().parents[1]
VENV_BIN = Path(sys.executable).parent


@pytest.fixture(scope="session", autouse=True)
def private_cache(tmp_path_factory):
    os.environ["MUSEL_CACHE_DIR"] = str(tmp_path_factory.mktemp("musel-cache"))
    yield


@pytest.fixture
def ros_context():
    """An rclpy context of the test's own (Jazzy has no `with rclpy.init()`)."""
    import rclpy

    context = rclpy.context.Context()
    rclpy.init(context=context)
    yield context
    rclpy.shutdown(context=context)
