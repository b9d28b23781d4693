"""Helpers for tests that talk to real nodes over DDS in one process."""
from __future__ import annotations

import time

from rclpy.executors import SingleThreadedExecutor

from musel_ros.ros.calls import wait_for_future

SERVICE_TIMEOUT = 10.0


class Graph:
    """Nodes under test plus a client node, spun by one executor in the test's thread."""

    def __init__(self, context, *nodes, executor=None):
        import rclpy

        self.client_node = rclpy.create_node("test_client", context=context)
        self.executor = executor or SingleThreadedExecutor(context=context)
        self.nodes = list(nodes)
        for node in (*nodes, self.client_node):
            self.executor.add_node(node)
        self._clients = {}

    def call(self, srv_type, name: str, request, timeout: float = SERVICE_TIMEOUT):
        client = self._clients.get(name)
        if client is None:
            client = self._clients[name] = self.client_node.create_client(srv_type, name)
        assert client.wait_for_service(timeout_sec=timeout), f"service {name} did not appear"
        future = client.call_async(request)
        assert wait_for_future(self.executor, future, timeout), f"service {name} did not answer within {timeout} s"
        return future.result()

    def close(self):
        self.executor.shutdown()
        for node in (*self.nodes, self.client_node):
            node.destroy_node()

    def spin_until(self, predicate, timeout: float = SERVICE_TIMEOUT):
        """Spin the graph until predicate() holds (e.g. a node received the task description)."""
        deadline = time.monotonic() + timeout
        while not predicate():
            assert time.monotonic() < deadline, "condition not reached in time"
            self.executor.spin_once(timeout_sec=0.05)
